#include "composed_current.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace undertow::currents {

namespace {

double smooth_ramp(double x) { // 0 below 0, 1 above 1, C1 between
    if (x <= 0) return 0;
    if (x >= 1) return 1;
    return x * x * (3 - 2 * x);
}

} // namespace

double Region::factor(const double p[3]) const {
    double f = 1.0;
    for (int k = 0; k < 3; ++k) {
        if (p[k] < lo[k] || p[k] > hi[k]) return 0.0;
        if (taper_m > 0) f *= smooth_ramp(std::min(p[k] - lo[k], hi[k] - p[k]) / taper_m);
    }
    return f;
}

bool Region::unbounded() const {
    for (int k = 0; k < 3; ++k)
        if (std::isfinite(lo[k]) || std::isfinite(hi[k])) return false;
    return true;
}

double TimeWindow::factor(double t) const {
    if (t < start_s || t > end_s) return 0.0;
    if (ramp_s <= 0) return 1.0;
    return smooth_ramp(std::min(t - start_s, end_s - t) / ramp_s);
}

void ComposedCurrent::eval(double t, std::span<const double> xyz, std::span<double> uvw,
                           std::span<uint8_t> valid) const {
    const size_t n = xyz.size() / 3;
    std::fill(uvw.begin(), uvw.end(), 0.0);
    std::fill(valid.begin(), valid.end(), uint8_t{1});
    std::vector<double> px, pu;
    std::vector<uint8_t> pv;
    std::vector<size_t> idx;
    std::vector<double> fac;
    for (const Term &term : terms_) {
        const double wt = term.weight * term.window.factor(t);
        if (wt == 0.0) continue;
        if (term.region.unbounded()) { // the common case: no copies, no gather
            pu.assign(xyz.size(), 0.0);
            pv.assign(n, 0);
            term.source->eval(t, xyz, pu, pv);
            for (size_t q = 0; q < n; ++q) {
                if (!pv[q]) {
                    valid[q] = 0;
                    continue;
                }
                for (size_t k = 0; k < 3; ++k) uvw[3 * q + k] += wt * pu[3 * q + k];
            }
            continue;
        }
        px.clear(), idx.clear(), fac.clear();
        for (size_t q = 0; q < n; ++q) {
            const double f = term.region.factor(&xyz[3 * q]);
            if (f == 0.0) continue;
            px.insert(px.end(), &xyz[3 * q], &xyz[3 * q] + 3);
            idx.push_back(q);
            fac.push_back(wt * f);
        }
        if (idx.empty()) continue;
        pu.assign(px.size(), 0.0);
        pv.assign(idx.size(), 0);
        term.source->eval(t, px, pu, pv);
        for (size_t j = 0; j < idx.size(); ++j) {
            const size_t q = idx[j];
            if (!pv[j]) {
                valid[q] = 0;
                continue;
            }
            for (size_t k = 0; k < 3; ++k) uvw[3 * q + k] += fac[j] * pu[3 * j + k];
        }
    }
    for (size_t q = 0; q < n; ++q)
        if (!valid[q])
            for (size_t k = 0; k < 3; ++k)
                uvw[3 * q + k] = std::numeric_limits<double>::quiet_NaN();
}

std::string ComposedCurrent::describe() const {
    std::string s;
    for (size_t i = 0; i < terms_.size(); ++i)
        s += (i ? "; " : "") + std::to_string(terms_[i].weight) + " x " +
             terms_[i].source->describe();
    return s.empty() ? "no sources (still water)" : s;
}

} // namespace undertow::currents
