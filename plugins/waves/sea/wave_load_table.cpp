#include "sea/wave_load_table.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "undertow/sdk/error.hpp"
#include "undertow/waves/linear_wave.hpp"

namespace undertow::waves {

namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;
bool deep(double k, double h) { return !std::isfinite(h) || k * h > 20.0; }
} // namespace

double WaveLoadTable::C(const Component &c, double z) const {
    if (deep(c.k, depth_)) return std::exp(c.k * z);
    return std::cosh(c.k * (z + depth_)) / std::cosh(c.k * depth_);
}
double WaveLoadTable::S(const Component &c, double z) const {
    if (deep(c.k, depth_)) return std::exp(c.k * z);
    return std::sinh(c.k * (z + depth_)) / std::cosh(c.k * depth_);
}

WaveLoadTable::WaveLoadTable(const WaveModel &model, std::vector<WaveComponent> sea,
                             double submergence, double nominal_speed, const Calibration &cal,
                             const std::function<void(size_t, size_t)> &progress)
    : sea_(calibrated_sea(std::move(sea), cal)), depth_(model.water().depth),
      g_(model.water().gravity), z0_(-submergence), delay_(cal.sensor_delay) {
    // The transfer is a smooth periodic function of the heading with M
    // harmonics: it is computed at 2M+1 headings and interpolated
    // trigonometrically onto the table, exactly for harmonics up to M.
    std::vector<cplx> basis;
    for (size_t n = 0; n < sea_.size(); ++n) {
        const WaveComponent &w = sea_[n];
        Component c;
        c.k = wave_number_in_current(w.omega, depth_, cal.current_along_waves, c.sigma, g_);
        if (!(c.sigma > 1e-6))
            throw Error(ENV_ERROR, "calibration.current_along_waves_m_s: the current blocks the "
                                   "sea's component of " +
                                       std::to_string(w.omega) + " rad/s");
        max_k_ = std::max(max_k_, c.k);
        c.cosd = std::cos(w.direction);
        c.sind = std::sin(w.direction);
        c.c0 = C(c, z0_);
        c.s0 = S(c, z0_);
        const int M = std::min(model.heading_harmonics(c.k), (kHeadings - 1) / 2);
        const int nb = 2 * M + 1;
        std::vector<std::array<cplx, 18>> samples(nb);
        for (int m = 0; m < nb; ++m) {
            const auto sp = model.speed_split(c.sigma, kTwoPi * m / nb, submergence, nominal_speed);
            for (int j = 0; j < 6; ++j) {
                const cplx channel = cal.channel_factor(j);
                samples[m][j] = channel * sp.hull0[j];
                samples[m][6 + j] = channel * sp.hull1[j];
                samples[m][12 + j] = channel * sp.fins1[j];
            }
        }
        std::vector<std::array<cplx, 18>> coef(nb);
        for (int q = -M; q <= M; ++q) {
            std::array<cplx, 18> sum{};
            for (int m = 0; m < nb; ++m) {
                const double a = -kTwoPi * q * m / nb;
                const cplx e(std::cos(a), std::sin(a));
                for (int j = 0; j < 18; ++j) sum[j] += samples[m][j] * e;
            }
            for (int j = 0; j < 18; ++j) coef[q + M][j] = sum[j] / static_cast<double>(nb);
        }
        c.table.assign(static_cast<size_t>(kHeadings) * 18, cplx(0));
        for (int h = 0; h < kHeadings; ++h) {
            const double beta = kTwoPi * h / kHeadings;
            for (int q = -M; q <= M; ++q) {
                const cplx e(std::cos(q * beta), std::sin(q * beta));
                for (int j = 0; j < 18; ++j)
                    c.table[static_cast<size_t>(h) * 18 + j] += coef[q + M][j] * e;
            }
        }
        comp_.push_back(std::move(c));
        if (progress) progress(n + 1, sea_.size());
    }
}

std::array<double, 6> WaveLoadTable::wrench(double t_now, const Eigen::Vector3d &p_now, double yaw,
                                            double speed) const {
    std::array<double, 6> out{};
    // A sensor delay looks τ back along the track; without one the call pays
    // for no trigonometry.
    const double t = t_now - delay_;
    const Eigen::Vector3d p =
        delay_ == 0
            ? p_now
            : Eigen::Vector3d(p_now -
                              delay_ * speed * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0.0));
    // Outside the water column the edge value (cosh overflows far below the
    // bottom: found by fuzz_eval).
    const double z = std::clamp(p.z(), -depth_, 0.0);
    const double aspeed = std::fabs(speed);
    for (size_t n = 0; n < comp_.size(); ++n) {
        const Component &c = comp_[n];
        const WaveComponent &w = sea_[n];
        double u = (w.direction - yaw) / kTwoPi;
        u -= std::floor(u);
        u *= kHeadings;
        int i0 = static_cast<int>(u);
        if (i0 >= kHeadings) i0 = kHeadings - 1;
        const double f = u - i0;
        const int i1 = (i0 + 1) % kHeadings;
        const cplx *h0 = &c.table[static_cast<size_t>(i0) * 18];
        const cplx *h1 = &c.table[static_cast<size_t>(i1) * 18];
        const double theta = w.omega * t - c.k * (p.x() * c.cosd + p.y() * c.sind) + w.phase;
        const cplx e = w.amplitude * cplx(std::cos(theta), std::sin(theta));
        const double dh = C(c, z) / c.c0, dv = S(c, z) / c.s0;
        for (int j = 0; j < 6; ++j) {
            const cplx a = h0[j] + speed * h0[6 + j] + aspeed * h0[12 + j];
            const cplx b = h1[j] + speed * h1[6 + j] + aspeed * h1[12 + j];
            const double re = std::real((a + f * (b - a)) * e);
            out[j] += (j == 2 || j == 4 ? dv : dh) * re;
        }
    }
    return out;
}

void WaveLoadTable::kinematics(double t, const double xyz[3], double vel[3], double acc[3]) const {
    for (int i = 0; i < 3; ++i) vel[i] = acc[i] = 0;
    const double z = std::clamp(xyz[2], -depth_, 0.0);
    for (size_t n = 0; n < comp_.size(); ++n) {
        const Component &c = comp_[n];
        const WaveComponent &w = sea_[n];
        const double theta = w.omega * t - c.k * (xyz[0] * c.cosd + xyz[1] * c.sind) + w.phase;
        const double ct = std::cos(theta), st = std::sin(theta);
        const double a = g_ * w.amplitude * c.k / c.sigma;
        const double cz = C(c, z), sz = S(c, z);
        vel[0] += a * cz * ct * c.cosd;
        vel[1] += a * cz * ct * c.sind;
        vel[2] -= a * sz * st;
        acc[0] -= a * w.omega * cz * st * c.cosd;
        acc[1] -= a * w.omega * cz * st * c.sind;
        acc[2] -= a * w.omega * sz * ct;
    }
}

double WaveLoadTable::elevation(double t, double x, double y) const {
    double eta = 0;
    for (size_t n = 0; n < comp_.size(); ++n) {
        const Component &c = comp_[n];
        const WaveComponent &w = sea_[n];
        eta += w.amplitude * std::cos(w.omega * t - c.k * (x * c.cosd + y * c.sind) + w.phase);
    }
    return eta;
}

} // namespace undertow::waves
