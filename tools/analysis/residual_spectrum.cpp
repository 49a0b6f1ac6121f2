#include "analysis/residual_spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace undertow::currents {

const std::vector<FrequencyBand> &residual_bands() {
    static const std::vector<FrequencyBand> bands = {
        {0.00010, 0.00417}, {0.03192, 0.04859}, {0.07218, 0.08884},
        {0.11243, 0.12910}, {0.15269, 0.16936}, {0.19295, 0.20961},
        {0.23320, 0.25100}, {0.26000, 0.29000}, {0.30000, 0.50000}};
    return bands;
}

namespace {

// Lomb-Scargle on the frequencies f0 + j df (cycles per hour) of x (mean
// removed, windowed): half the squared projections on the cosine and sine
// about the time offset that makes them orthogonal (a sinusoid of amplitude
// A over N samples gives about N A² / 4). The projections come from the
// sums Σ x e^{iωt} and Σ e^{2iωt}, advanced from one frequency to the next
// by a rotation per sample rather than a sine and cosine per pair.
std::vector<double> lomb_scargle(const std::vector<double> &t, const std::vector<double> &x,
                                 double f0, double df, size_t count) {
    using cd = std::complex<double>;
    std::vector<cd> z1(count), z2(count);
    for (size_t i = 0; i < t.size(); ++i) {
        const double a0 = 2 * M_PI * f0 * t[i], da = 2 * M_PI * df * t[i];
        cd e1 = std::polar(1.0, a0), e2 = std::polar(1.0, 2 * a0);
        const cd step1 = std::polar(1.0, da), step2 = std::polar(1.0, 2 * da);
        for (size_t j = 0; j < count; ++j) {
            z1[j] += x[i] * e1, z2[j] += e2;
            e1 *= step1, e2 *= step2;
        }
    }
    const double half_n = 0.5 * static_cast<double>(t.size());
    std::vector<double> p(count);
    for (size_t j = 0; j < count; ++j) {
        const cd turned = z1[j] * std::polar(1.0, -0.5 * std::arg(z2[j]));
        const double r = 0.5 * std::abs(z2[j]);
        p[j] = 0.5 * (turned.real() * turned.real() / std::max(half_n + r, 1e-300) +
                      turned.imag() * turned.imag() / std::max(half_n - r, 1e-300));
    }
    return p;
}

} // namespace

std::vector<double> band_power_at(const std::vector<double> &t_h, const std::vector<double> &e,
                                  const std::vector<double> &constituent_cph) {
    const size_t n = t_h.size();
    std::vector<double> out(constituent_cph.size(), 0.0);
    if (n < 4 || !(t_h.back() > t_h.front())) return out;
    const double span = t_h.back() - t_h.front(), dt = span / static_cast<double>(n - 1),
                 record = dt * static_cast<double>(n);
    // The window over the record's time, so that a gap is a gap in it too.
    std::vector<double> x(n), t(n);
    double mean = 0;
    for (double v : e) mean += v;
    mean /= static_cast<double>(n);
    double w2 = 0;
    for (size_t i = 0; i < n; ++i) {
        const double w = 0.5 - 0.5 * std::cos(2 * M_PI * (t_h[i] - t_h.front()) / record);
        x[i] = w * (e[i] - mean), t[i] = t_h[i] - t_h.front(), w2 += w * w;
    }
    const double density = 2 * dt * static_cast<double>(n) / std::max(w2, 1e-300);
    // The record's Fourier frequencies k / record, at most 500 a band.
    const auto &bands = residual_bands();
    const size_t top = n / 2;
    std::vector<double> band_mean(bands.size(), std::numeric_limits<double>::quiet_NaN());
    for (size_t b = 0; b < bands.size(); ++b) {
        const auto k0 = static_cast<size_t>(std::ceil(bands[b].lo_cph * record));
        const auto k1 =
            std::min(top - 1, static_cast<size_t>(std::floor(bands[b].hi_cph * record)));
        if (k0 < 1 || k1 < k0) continue;
        const size_t count = std::min<size_t>(k1 - k0 + 1, 500);
        const double step =
            count == 1 ? 1.0 : static_cast<double>(k1 - k0) / static_cast<double>(count - 1);
        const std::vector<double> p =
            lomb_scargle(t, x, static_cast<double>(k0) / record, step / record, count);
        double sum = 0;
        size_t used = 0;
        for (size_t j = 0; j < count; ++j) {
            // A bin nearest a fitted constituent holds what the fit left of
            // it, not the background.
            const double k = static_cast<double>(k0) + step * static_cast<double>(j);
            bool at_constituent = false;
            for (double c : constituent_cph)
                at_constituent = at_constituent || std::fabs(c * record - k) < 0.5 * step;
            if (at_constituent) continue;
            sum += density * p[j];
            ++used;
        }
        if (used > 0) band_mean[b] = sum / static_cast<double>(used);
    }
    for (size_t c = 0; c < constituent_cph.size(); ++c) {
        double best = std::numeric_limits<double>::infinity();
        for (size_t b = 0; b < bands.size(); ++b) {
            if (std::isnan(band_mean[b])) continue;
            const double f = constituent_cph[c];
            const double d = f < bands[b].lo_cph   ? bands[b].lo_cph - f
                             : f > bands[b].hi_cph ? f - bands[b].hi_cph
                                                   : 0.0;
            if (d < best) best = d, out[c] = band_mean[b] / record;
        }
    }
    return out;
}

} // namespace undertow::currents
