#include "common/significance.hpp"

#include "common/normal_deviate.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <random>

namespace undertow::diagnose {

namespace {

struct Squares {
    double mean = 0, noise = 0;
    size_t rows = 0, count = 0;
};

Squares squares(const std::vector<cplx> &e, const std::vector<double> &w, const Sequences &seq) {
    Squares s;
    double sum = 0, diff = 0;
    for (const auto &q : seq) {
        for (size_t i = 0; i < q.size(); ++i) {
            sum += w[q[i]] * std::norm(e[q[i]]), ++s.rows;
            if (i + 2 >= q.size()) continue;
            // A sequence stays in one mode, so its rows share one weight.
            diff += w[q[i + 1]] * std::norm(e[q[i]] - 2.0 * e[q[i + 1]] + e[q[i + 2]]), ++s.count;
        }
    }
    if (s.rows) s.mean = sum / static_cast<double>(s.rows);
    if (s.count) s.noise = diff / (6.0 * static_cast<double>(s.count));
    return s;
}

// The ratio's 99th percentile for white noise on sequences of these
// lengths, by simulation (400 seeded draws). It depends on nothing else, so
// a diagnosis that asks it for every trial on the same rows computes it
// once.
double null_threshold(const Sequences &seq, bool stated) {
    std::vector<size_t> shape;
    for (const auto &q : seq) shape.push_back(q.size());
    shape.push_back(stated ? 1 : 0);
    static std::mutex mutex;
    static std::map<std::vector<size_t>, double> known;
    {
        std::lock_guard<std::mutex> lock(mutex);
        if (auto it = known.find(shape); it != known.end()) return it->second;
        if (known.size() > 256) known.clear();
    }
    Sequences local;
    size_t rows = 0;
    for (const auto &q : seq) {
        local.emplace_back(q.size());
        for (size_t &r : local.back()) r = rows++;
    }
    std::mt19937_64 rng(1);
    std::vector<cplx> z(rows);
    const std::vector<double> unit(rows, 1.0);
    std::vector<double> draws;
    constexpr int kDraws = 400;
    for (int d = 0; d < kDraws; ++d) {
        for (auto &x : z) {
            const double re = normal_deviate(rng), im = normal_deviate(rng);
            x = cplx(re, im); // in this order, whatever the compiler's for arguments
        }
        const Squares n = squares(z, unit, local);
        draws.push_back(stated ? n.mean / 2.0 : (n.noise > 0 ? n.mean / n.noise : 0.0));
    }
    std::sort(draws.begin(), draws.end());
    const double threshold = draws[static_cast<size_t>(0.99 * kDraws)];
    std::lock_guard<std::mutex> lock(mutex);
    known.emplace(shape, threshold);
    return threshold;
}

} // namespace

NoiseEstimate white_noise(const std::vector<cplx> &e, const std::vector<double> &w,
                          const Sequences &seq) {
    const Squares s = squares(e, w, seq);
    return {s.noise, s.count};
}

StructureTest test_structure(const std::vector<cplx> &e, const std::vector<double> &w,
                             const Sequences &seq, double known_variance) {
    StructureTest t;
    const Squares s = squares(e, w, seq);
    t.rows = s.rows;
    t.rms = std::sqrt(s.mean);
    const bool stated = known_variance > 0;
    if (!stated && s.count < 10) return t;
    t.judged = true;
    t.noise_from = stated ? "stated uncertainty" : "second differences";
    const double noise = stated ? known_variance : s.noise;
    t.noise_rms = std::sqrt(noise);
    t.statistic = noise > 0 ? s.mean / noise : (s.mean > 0 ? INFINITY : 0.0);
    t.threshold = null_threshold(seq, stated);
    t.significant = t.statistic > t.threshold;
    return t;
}

nlohmann::json to_json(const StructureTest &t) {
    if (!t.judged)
        return {{"judged", false},
                {"why", "too few neighbouring measurements (10 second differences needed) to "
                        "estimate the noise"},
                {"rms", t.rms},
                {"rows", t.rows}};
    return {{"judged", true},
            {"significant", t.significant},
            {"statistic", t.statistic},
            {"threshold", t.threshold},
            {"statistic_meaning", "mean square of what is left over the noise variance; the "
                                  "threshold is its 99th percentile for white noise"},
            {"rms", t.rms},
            {"noise_rms", t.noise_rms},
            {"noise_from", t.noise_from},
            {"rows", t.rows}};
}

PaymentTest test_payment(const std::vector<cplx> &before, const std::vector<cplx> &after,
                         const std::vector<double> &w, const std::vector<size_t> &held) {
    PaymentTest p;
    const size_t n = held.size();
    if (n == 0) return p;
    // q: what the change δ takes out of the error before it; q0: the same
    // projection of what is left after it, which is how much such a
    // projection moves when there is nothing more to take out.
    std::vector<double> q0(n);
    double fall = 0, sum = 0, sum0 = 0;
    for (size_t i = 0; i < n; ++i) {
        const size_t r = held[i];
        const cplx d = before[r] - after[r];
        fall += w[r] * (std::norm(before[r]) - std::norm(after[r]));
        sum += 2 * w[r] * std::real(std::conj(d) * before[r]);
        q0[i] = 2 * w[r] * std::real(std::conj(d) * after[r]);
        sum0 += q0[i];
    }
    p.gain = fall / static_cast<double>(n);
    const double mean0 = sum0 / static_cast<double>(n);
    const size_t lags = std::min<size_t>(n - 1, static_cast<size_t>(std::ceil(std::sqrt(n))));
    double var = 0;
    for (size_t i = 0; i < n; ++i) var += (q0[i] - mean0) * (q0[i] - mean0);
    for (size_t k = 1; k <= lags; ++k) {
        double c = 0;
        for (size_t i = k; i < n; ++i) c += (q0[i] - mean0) * (q0[i - k] - mean0);
        var += 2 * (1 - static_cast<double>(k) / static_cast<double>(lags + 1)) * c;
    }
    var = std::max(var, 0.0);
    p.z = var > 0 ? sum / std::sqrt(var) : (sum > 0 ? INFINITY : 0.0);
    return p;
}

double critical_z(size_t comparisons, double alpha) {
    const double tail = alpha / static_cast<double>(std::max<size_t>(comparisons, 1));
    double lo = 0, hi = 40;
    for (int i = 0; i < 200; ++i) {
        const double mid = (lo + hi) / 2;
        (0.5 * std::erfc(mid / std::numbers::sqrt2) > tail ? lo : hi) = mid;
    }
    return lo;
}

} // namespace undertow::diagnose
