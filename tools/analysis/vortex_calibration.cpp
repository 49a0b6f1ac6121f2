#include "analysis/vortex_calibration.hpp"

#include <algorithm>
#include <cmath>

#include "undertow/vortex/vortex_field.hpp"

namespace undertow::currents {

namespace {

// Autocorrelation of the fluctuations at a lag of k cells along one axis.
double autocorrelation(size_t nx, size_t ny, const std::vector<double> &u,
                       const std::vector<double> &v, const std::vector<uint8_t> &valid, double mu,
                       double mv, size_t k, bool along_x) {
    double num = 0, den = 0;
    for (size_t j = 0; j < ny; ++j)
        for (size_t i = 0; i < nx; ++i) {
            const size_t a = j * nx + i;
            if (!valid[a]) continue;
            den += (u[a] - mu) * (u[a] - mu) + (v[a] - mv) * (v[a] - mv);
            const size_t i2 = along_x ? i + k : i, j2 = along_x ? j : j + k;
            if (i2 >= nx || j2 >= ny) continue;
            const size_t b = j2 * nx + i2;
            if (!valid[b]) continue;
            num += (u[a] - mu) * (u[b] - mu) + (v[a] - mv) * (v[b] - mv);
        }
    return den > 0 ? num / den : 0.0;
}

double efold(const std::vector<double> &axis, size_t nx, size_t ny, const std::vector<double> &u,
             const std::vector<double> &v, const std::vector<uint8_t> &valid, double mu, double mv,
             bool along_x) {
    const size_t n = along_x ? nx : ny;
    const double d =
        axis.size() > 1 ? (axis.back() - axis.front()) / static_cast<double>(axis.size() - 1) : 1.0;
    double prev = 1.0;
    for (size_t k = 1; k < n; ++k) {
        const double r = autocorrelation(nx, ny, u, v, valid, mu, mv, k, along_x);
        if (r < std::exp(-1.0)) {
            const double f = (prev - std::exp(-1.0)) / (prev - r);
            return d * (static_cast<double>(k - 1) + f);
        }
        prev = r;
    }
    return d * static_cast<double>(n);
}

} // namespace

FieldStats grid_statistics(const std::vector<double> &x, const std::vector<double> &y,
                           const std::vector<double> &u, const std::vector<double> &v,
                           const std::vector<uint8_t> &valid) {
    FieldStats s;
    double su = 0, sv = 0, ss = 0, ss2 = 0;
    for (size_t i = 0; i < u.size(); ++i) {
        if (!valid[i]) continue;
        const double sp = std::hypot(u[i], v[i]);
        su += u[i], sv += v[i], ss += sp, ss2 += sp * sp;
        ++s.samples;
    }
    if (s.samples == 0) return s;
    const double n = static_cast<double>(s.samples);
    s.mean_speed = ss / n;
    s.std_speed = std::sqrt(std::max(0.0, ss2 / n - s.mean_speed * s.mean_speed));
    const double mu = su / n, mv = sv / n;
    s.correlation_length_m = 0.5 * (efold(x, x.size(), y.size(), u, v, valid, mu, mv, true) +
                                    efold(y, x.size(), y.size(), u, v, valid, mu, mv, false));
    return s;
}

namespace {

FieldStats model_stats(const vortex::VortexFieldParams &p, const std::vector<double> &x,
                       const std::vector<double> &y, const std::vector<uint8_t> &valid) {
    vortex::VortexField f(p);
    std::vector<double> xyz;
    for (double yy : y)
        for (double xx : x) xyz.insert(xyz.end(), {xx, yy, 0.0});
    std::vector<double> uvw(xyz.size()), u, v;
    f.velocity(0.0, xyz, uvw);
    for (size_t i = 0; i < uvw.size() / 3; ++i)
        u.push_back(uvw[3 * i]), v.push_back(uvw[3 * i + 1]);
    return grid_statistics(x, y, u, v, valid);
}

} // namespace

VortexCalibration calibrate_vortex(const std::vector<double> &x, const std::vector<double> &y,
                                   const std::vector<uint8_t> &valid, const FieldStats &target,
                                   vortex::VortexFieldParams start) {
    VortexCalibration c;
    c.target = target;
    start.layers = 1;
    start.noise.enabled = false;
    start.domain_m = {x.front(), x.back(), y.front(), y.back()};
    const double area = (x.back() - x.front()) * (y.back() - y.front());
    const double d0 = 0.5 * (start.core_radius_min + start.core_radius_max);
    auto candidate = [&](double scale) {
        vortex::VortexFieldParams p = start;
        p.core_radius_min *= scale;
        p.core_radius_max *= scale;
        // Γ scales with δ so that the core speed Γ/(2πδ) keeps its range.
        p.circulation_min *= scale;
        p.circulation_max *= scale;
        const double spacing = 6.4 * d0 * scale;
        const int n =
            static_cast<int>(std::clamp(std::round(area / (spacing * spacing)), 8.0, 3000.0));
        p.vortices_min = p.vortices_max = n;
        p.velocity_scale = 1.0;
        return p;
    };
    c.before = model_stats(start, x, y, valid);
    double best_err = INFINITY;
    for (int k = 0; k <= 48; ++k) {
        const double scale = std::pow(10.0, 0.0 + 4.0 * k / 48.0); // 1 .. 10^4
        vortex::VortexFieldParams p = candidate(scale);
        const FieldStats s = model_stats(p, x, y, valid);
        if (s.correlation_length_m <= 0) continue;
        const double err =
            std::fabs(std::log(s.correlation_length_m / target.correlation_length_m));
        if (err < best_err) best_err = err, c.core_scale = scale, c.params = p;
    }
    const FieldStats unit = model_stats(c.params, x, y, valid);
    c.params.velocity_scale = unit.mean_speed > 0 ? target.mean_speed / unit.mean_speed : 1.0;
    c.after = model_stats(c.params, x, y, valid);
    return c;
}

} // namespace undertow::currents
