#include "currents/current_residual.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <numbers>
#include <string>

namespace undertow::diagnose {

namespace {
constexpr double kPi = std::numbers::pi;
}

ResidualStats residual_stats(const std::vector<double> &ru, const std::vector<double> &rv, size_t b,
                             size_t e) {
    ResidualStats s;
    const double n = static_cast<double>(e - b);
    for (size_t i = b; i < e; ++i) {
        s.rms_u += ru[i] * ru[i], s.rms_v += rv[i] * rv[i];
        s.bias_u += ru[i], s.bias_v += rv[i];
    }
    s.rms = std::sqrt((s.rms_u + s.rms_v) / n);
    s.rms_u = std::sqrt(s.rms_u / n), s.rms_v = std::sqrt(s.rms_v / n);
    s.bias_u /= n, s.bias_v /= n;
    return s;
}
nlohmann::json to_json(const ResidualStats &s) {
    return {{"rms", s.rms},
            {"by_channel",
             {{"u", {{"rms", s.rms_u}, {"bias", s.bias_u}}},
              {"v", {{"rms", s.rms_v}, {"bias", s.bias_v}}}}}};
}

nlohmann::json rotary_peaks(const CurrentRecord &r, const std::vector<double> &ru,
                            const std::vector<double> &rv, size_t n) {
    const double span = r.t[n - 1] - r.t[0];
    nlohmann::json out = nlohmann::json::array();
    if (span < 6 * 3600) return out;
    struct Peak {
        double period_h, amp;
        const char *sense;
    };
    std::vector<Peak> peaks;
    for (double sense : {1.0, -1.0}) {
        double last = 0, before = 0;
        const double f_hi = 2 * kPi / 7200, f_lo = 2 * kPi / (span / 3), df = 2 * kPi / (4 * span);
        for (double f = f_lo; f <= f_hi; f += df) {
            std::complex<double> c = 0;
            const size_t step = std::max<size_t>(1, n / 4000);
            size_t m = 0;
            for (size_t i = 0; i < n; i += step, ++m)
                c += std::complex<double>(ru[i], rv[i]) * std::polar(1.0, sense * f * r.t[i]);
            const double a = std::abs(c) / static_cast<double>(m);
            if (last > before && last > a)
                peaks.push_back({2 * kPi / (f - df) / 3600, last,
                                 sense > 0 ? "clockwise" : "counter-clockwise"});
            before = last, last = a;
        }
    }
    std::sort(peaks.begin(), peaks.end(),
              [](const Peak &a, const Peak &b) { return a.amp > b.amp; });
    // A record with gaps spreads each line into side lobes that are local
    // maxima too (M2's hid K1 at the NOAA station). Strongest first, each
    // line is fitted and taken out of the samples before the next is
    // judged: a peak that loses over half its amplitude with the stronger
    // lines gone was their side lobe.
    const size_t step = std::max<size_t>(1, n / 4000);
    std::vector<std::complex<double>> z;
    std::vector<double> t;
    for (size_t i = 0; i < n; i += step) z.emplace_back(ru[i], rv[i]), t.push_back(r.t[i]);
    for (size_t k = 0; k < peaks.size() && k < 40 && out.size() < 6; ++k) {
        const Peak &p = peaks[k];
        const double sense = std::string(p.sense) == "clockwise" ? 1.0 : -1.0;
        const double f = 2 * kPi / (p.period_h * 3600);
        std::complex<double> c = 0;
        for (size_t i = 0; i < z.size(); ++i) c += z[i] * std::polar(1.0, sense * f * t[i]);
        c /= static_cast<double>(z.size());
        if (std::abs(c) < 0.5 * p.amp) continue;
        for (size_t i = 0; i < z.size(); ++i) z[i] -= c * std::polar(1.0, -sense * f * t[i]);
        out.push_back(
            {{"period_h", p.period_h}, {"amplitude_m_s", std::abs(c)}, {"rotation", p.sense}});
    }
    return out;
}

nlohmann::json residual_by_depth(const CurrentRecord &r, const std::vector<double> &ru,
                                 const std::vector<double> &rv) {
    std::vector<double> z = r.z;
    std::sort(z.begin(), z.end());
    z.erase(std::unique(z.begin(), z.end()), z.end());
    const bool binned = z.size() > 8;
    const double lo = z.front(), hi = z.back(), w = binned ? (hi - lo) / 8 : 1.0;
    std::map<double, std::pair<double, size_t>> g;
    for (size_t i = 0; i < r.size(); ++i) {
        const double key =
            binned ? lo + w * (std::min(7.0, std::floor((r.z[i] - lo) / w)) + 0.5) : r.z[i];
        auto &[s, n] = g[key];
        s += ru[i] * ru[i] + rv[i] * rv[i], ++n;
    }
    nlohmann::json out = nlohmann::json::array();
    for (const auto &[key, sn] : g)
        out.push_back({{binned ? "z_bin_centre_m" : "z_m", key},
                       {"samples", sn.second},
                       {"rms_m_s", std::sqrt(sn.first / static_cast<double>(sn.second))}});
    return out;
}

} // namespace undertow::diagnose
