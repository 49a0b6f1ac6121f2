#include "waves/wave_error.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>

#include "undertow/sdk/error.hpp"

namespace undertow::diagnose {

const char *const kWaveUnits[6] = {"N", "N", "N", "N m", "N m", "N m"};

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Simulated against measured over a set of rows: the amplitude ratio as
// sqrt(Σ|sim|² / Σ|meas|²) and the phase error as arg Σ sim·conj(meas),
// so that rows where a mode carries next to nothing (yaw in head seas) do
// not decide either.
struct Agreement {
    double ss = 0, mm = 0;
    cplx cross = 0;
    void add(cplx sim, cplx meas) {
        ss += std::norm(sim), mm += std::norm(meas), cross += sim * std::conj(meas);
    }
    double ratio() const { return mm > 0 ? std::sqrt(ss / mm) : 0.0; }
    double phase_deg() const { return std::arg(cross) / kDeg; }
};

} // namespace

// The held-out conditions of a frequency table: the distinct conditions in
// sorted order, shuffled by Fisher-Yates with mt19937_64 (the draw is
// specified to the bit, unlike std::shuffle's), the first share held out.
std::vector<char> split_wave_rows(const WaveRecord &rec, double holdout, uint64_t seed) {
    std::vector<char> train(rec.rows.size(), 1);
    // A time series's parts, or those a held-out file gave (heldout_join).
    const bool parts_given =
        !rec.rows.empty() &&
        std::all_of(rec.rows.begin(), rec.rows.end(), [](const auto &m) { return m.part >= 0; });
    if (parts_given) {
        for (size_t r = 0; r < rec.rows.size(); ++r) train[r] = rec.rows[r].part == 0;
        return train;
    }
    std::vector<size_t> of;
    const size_t count = number_conditions(rec, of);
    std::vector<size_t> order(count);
    for (size_t i = 0; i < count; ++i) order[i] = i;
    std::mt19937_64 rng(seed);
    for (size_t i = count; i > 1; --i) std::swap(order[i - 1], order[rng() % i]);
    const size_t held = static_cast<size_t>(std::lround(holdout * static_cast<double>(count)));
    std::vector<char> out_of_fit(count, 0);
    for (size_t i = 0; i < held; ++i) out_of_fit[order[i]] = 1;
    for (size_t r = 0; r < rec.rows.size(); ++r) train[r] = !out_of_fit[of[r]];
    return train;
}

// Error of a prediction: relative RMS over every row (each mode's error over
// its RMS measured load), and per mode in its units (the load itself, N or
// N m, not per wave amplitude) beside the mode's RMS measured load and the
// ratio of the two.
nlohmann::json error_of(const WaveRecord &rec, const std::vector<cplx> &pred,
                        const std::vector<double> &weight, const std::vector<char> &train,
                        int part) {
    double total = 0;
    size_t n = 0;
    struct Mode {
        double se = 0, bias = 0, measured_sq = 0;
        size_t count = 0;
        Agreement agree;
    };
    std::map<int, Mode> m;
    for (size_t r = 0; r < rec.rows.size(); ++r) {
        if (part >= 0 && (train[r] != 0) != (part == 0)) continue;
        if (weight[r] == 0) continue; // a channel left out
        const auto &row = rec.rows[r];
        const cplx e = row.load - pred[r];
        total += weight[r] * std::norm(e), ++n;
        Mode &x = m[row.mode];
        x.se += std::norm(e), x.bias += std::abs(pred[r]) - std::abs(row.load), ++x.count;
        x.measured_sq += std::norm(row.load);
        x.agree.add(pred[r], row.load);
    }
    nlohmann::json by = nlohmann::json::object();
    for (const auto &[mode, x] : m) {
        const double c = static_cast<double>(x.count);
        by[kWaveModes[mode]] = {
            {"rms", std::sqrt(x.se / c)},
            {"unit", kWaveUnits[mode]},
            {"measured_rms", std::sqrt(x.measured_sq / c)},
            {"relative_rms", x.measured_sq > 0 ? std::sqrt(x.se / x.measured_sq) : 0.0},
            {"bias", x.bias / c},
            {"amplitude_ratio", x.agree.ratio()},
            {"phase_error_deg", x.agree.phase_deg()}};
    }
    return {{"rms", n ? std::sqrt(total / static_cast<double>(n)) : 0.0}, {"by_channel", by}};
}

// Per mode against ω, over the conditions at that ω.
nlohmann::json against_frequency(const WaveRecord &rec, const std::vector<cplx> &pred,
                                 const std::vector<double> &weight) {
    std::map<int, std::map<double, Agreement>> agree;
    for (size_t r = 0; r < rec.rows.size(); ++r)
        if (weight[r] > 0)
            agree[rec.rows[r].mode][rec.rows[r].omega].add(pred[r], rec.rows[r].load);
    nlohmann::json out = nlohmann::json::object();
    for (const auto &[mode, byw] : agree) {
        nlohmann::json list = nlohmann::json::array();
        for (const auto &[w, a] : byw)
            list.push_back({{"omega_rad_s", w},
                            {"amplitude_ratio", a.ratio()},
                            {"phase_error_deg", a.phase_deg()}});
        out[kWaveModes[mode]] = list;
    }
    return out;
}

PhaseSplit phase_split(const std::vector<cplx> &d, const std::vector<cplx> &ref,
                       const std::vector<double> &we, const std::vector<double> &w) {
    double sa = 0, sv = 0, s = 0;
    cplx mean = 0;
    for (size_t r = 0; r < d.size(); ++r) {
        if (!(std::abs(ref[r]) > 0) || !(std::fabs(we[r]) > 0)) continue;
        const cplx a = ref[r] / std::abs(ref[r]);
        const cplx v = a / cplx(0, we[r] > 0 ? 1 : -1);
        const double pa = std::real(d[r] * std::conj(a)), pv = std::real(d[r] * std::conj(v));
        sa += w[r] * pa * pa, sv += w[r] * pv * pv, s += w[r] * std::norm(d[r]);
        mean += w[r] * d[r] * std::conj(a);
    }
    if (!(s > 0)) return {};
    return {sa / s, sv / s, std::arg(mean) / kDeg};
}

// The relative residual grouped by a condition: its RMS per distinct value.
nlohmann::json by_condition(const WaveRecord &rec, const std::vector<cplx> &pred,
                            const std::vector<double> &weight, double WaveMeasurement::*field,
                            double unit) {
    std::map<double, std::pair<double, size_t>> g;
    for (size_t r = 0; r < rec.rows.size(); ++r) {
        if (weight[r] == 0) continue;
        auto &[s, n] = g[rec.rows[r].*field / unit];
        s += weight[r] * std::norm(rec.rows[r].load - pred[r]), ++n;
    }
    nlohmann::json out = nlohmann::json::array();
    for (const auto &[v, sn] : g)
        out.push_back({{"value", std::isfinite(v) ? nlohmann::json(v) : nlohmann::json("inf")},
                       {"relative_rms", std::sqrt(sn.first / static_cast<double>(sn.second))}});
    return out;
}

// A mode that carries almost nothing (surge in beam seas) would weigh its
// rounding noise as much as the others' loads: below 1e-3 of the largest of
// its kind (forces, moments) it is left out, and said so.
std::vector<double> weigh_channels(const WaveRecord &rec, const std::vector<char> &train,
                                   nlohmann::json &ignored) {
    const size_t n = rec.rows.size();
    std::vector<double> weight(n, 0);
    ignored = nlohmann::json::object();
    std::map<int, std::pair<double, size_t>> s;
    for (size_t r = 0; r < n; ++r)
        if (train[r])
            s[rec.rows[r].mode].first += std::norm(rec.rows[r].load), ++s[rec.rows[r].mode].second;
    double largest[2] = {0, 0};
    for (const auto &[mode, v] : s)
        largest[mode / 3] =
            std::max(largest[mode / 3], std::sqrt(v.first / static_cast<double>(v.second)));
    for (size_t r = 0; r < n; ++r) {
        const int mode = rec.rows[r].mode;
        auto it = s.find(mode);
        if (it == s.end() || !(it->second.first > 0))
            throw Error(ENV_ERROR, rec.file + ": row " + std::to_string(rec.rows[r].line) +
                                       ": the " + kWaveModes[mode] +
                                       " load has no measured training data to judge it by");
        const double rms = std::sqrt(it->second.first / static_cast<double>(it->second.second));
        if (rms < 1e-3 * largest[mode / 3]) {
            ignored[kWaveModes[mode]] = "its RMS measured load, " + std::to_string(rms) + " " +
                                        kWaveUnits[mode] + ", is below 1e-3 of the largest " +
                                        (mode < 3 ? "force" : "moment");
            continue;
        }
        weight[r] = 1.0 / (rms * rms);
    }
    return weight;
}

} // namespace undertow::diagnose
