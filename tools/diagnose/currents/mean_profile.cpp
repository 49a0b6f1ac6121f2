#include "currents/mean_profile.hpp"

#include <cmath>
#include <map>

namespace undertow::diagnose {

std::optional<nlohmann::json> mean_profile(const CurrentRecord &rec, const CurrentSeries &s) {
    bool repeats = false;
    for (size_t i = 1; i < rec.size() && !repeats; ++i) repeats = rec.t[i] == rec.t[i - 1];
    struct Sums {
        double n = 0, u = 0, v = 0, uu = 0, vv = 0, bu = 0, bv = 0, xu = 0, xv = 0;
    };
    std::map<double, Sums> at;
    for (size_t i = 0; i < rec.size(); ++i) {
        Sums &a = at[rec.z[i]];
        a.n += 1, a.u += rec.u[i], a.v += rec.v[i];
        a.uu += rec.u[i] * rec.u[i], a.vv += rec.v[i] * rec.v[i];
        a.bu += s.base_u[i], a.bv += s.base_v[i], a.xu += s.ext_u[i], a.xv += s.ext_v[i];
    }
    if (!repeats || at.size() < 3) return std::nullopt;
    nlohmann::json depths = nlohmann::json::array();
    // The shear: the measured means against z, each depth weighed by its samples.
    double sw = 0, sz = 0, szz = 0, su = 0, sv = 0, szu = 0, szv = 0;
    for (const auto &[z, a] : at) {
        const double mu = a.u / a.n, mv = a.v / a.n;
        depths.push_back({{"z_m", z},
                          {"samples", a.n},
                          {"measured_m_s", {mu, mv}},
                          {"measured_std_m_s",
                           {std::sqrt(std::max(0.0, a.uu / a.n - mu * mu)),
                            std::sqrt(std::max(0.0, a.vv / a.n - mv * mv))}},
                          {"baseline_m_s", {a.bu / a.n, a.bv / a.n}},
                          {"extended_m_s", {a.xu / a.n, a.xv / a.n}}});
        sw += a.n, sz += a.n * z, szz += a.n * z * z, su += a.u, sv += a.v;
        szu += z * a.u, szv += z * a.v;
    }
    const double det = sw * szz - sz * sz;
    nlohmann::json out = {{"depths", depths}};
    if (det > 0)
        out["measured_shear_1_s"] = {{"du_dz", (sw * szu - sz * su) / det},
                                     {"dv_dz", (sw * szv - sz * sv) / det},
                                     {"meaning", "least squares of the mean profile against z "
                                                 "(z up, so a current growing upwards is > 0)"}};
    if (std::isfinite(rec.instrument_depth_m))
        out["instrument"] = {{"depth_m", rec.instrument_depth_m},
                             {"looking", rec.upward_looking ? "up" : "down"}};
    return out;
}

} // namespace undertow::diagnose
