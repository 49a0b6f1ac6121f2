#include "sea/slow_drift_table.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "undertow/waves/linear_wave.hpp"

namespace undertow::waves {

namespace {
constexpr double kTwoPi = 2 * std::numbers::pi;
using cplx = std::complex<double>;
} // namespace

SlowDriftTable::SlowDriftTable(const WaveModel &model, const std::vector<WaveComponent> &sea,
                               double submergence, const Calibration &cal,
                               const std::function<void(size_t, size_t)> &progress)
    : sea_(sea), depth_(model.water().depth), z0_(-submergence) {
    std::vector<double> headings;
    for (int h = 0; h < kHeadings; ++h) headings.push_back(kTwoPi * h / kHeadings);
    // The components' intrinsic frequencies (a current along the waves
    // Doppler-shifts them, as in the first-order table).
    std::vector<double> sigma(sea_.size());
    comp_.resize(sea_.size());
    for (size_t n = 0; n < sea_.size(); ++n) {
        Component &c = comp_[n];
        const double g = model.water().gravity;
        c.wave = RegularWave{
            sea_[n].amplitude,
            sea_[n].omega,
            sea_[n].direction,
            depth_,
            sea_[n].phase,
            g,
            wave_number_in_current(sea_[n].omega, depth_, cal.current_along_waves, sigma[n], g)};
        c.cosd = std::cos(sea_[n].direction), c.sind = std::sin(sea_[n].direction);
        c.c0 = c.wave.C(z0_);
    }
    // The frequencies solved: each distinct one when there are few, else
    // kFrequencies spread evenly over the sea's band, linear between them.
    std::vector<double> nodes = sigma;
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    if (nodes.size() > kFrequencies) {
        const double lo = nodes.front(), hi = nodes.back();
        nodes.clear();
        for (size_t i = 0; i < kFrequencies; ++i)
            nodes.push_back(lo + (hi - lo) * static_cast<double>(i) / (kFrequencies - 1));
    }
    std::vector<std::vector<Vector6d>> solved;
    for (size_t i = 0; i < nodes.size(); ++i) {
        solved.push_back(model.mean_load(nodes[i], headings, submergence));
        if (progress) progress(i + 1, nodes.size());
    }
    for (size_t n = 0; n < sea_.size(); ++n) {
        const auto hi = std::lower_bound(nodes.begin(), nodes.end(), sigma[n]);
        const size_t j1 =
            std::min<size_t>(static_cast<size_t>(hi - nodes.begin()), nodes.size() - 1);
        const size_t j0 = j1 == 0 ? 0 : j1 - 1;
        const double f =
            nodes[j1] > nodes[j0]
                ? std::clamp((sigma[n] - nodes[j0]) / (nodes[j1] - nodes[j0]), 0.0, 1.0)
                : 0.0;
        Component &c = comp_[n];
        for (int h = 0; h < kHeadings; ++h)
            c.table.push_back((1 - f) * solved[j0][static_cast<size_t>(h)] +
                              f * solved[j1][static_cast<size_t>(h)]);
    }
}

Vector6d SlowDriftTable::at(const Component &c, double relative_heading) const {
    double u = relative_heading / kTwoPi;
    u -= std::floor(u);
    u *= kHeadings;
    const int i0 = std::min(static_cast<int>(u), kHeadings - 1), i1 = (i0 + 1) % kHeadings;
    const double f = u - i0;
    return (1 - f) * c.table[static_cast<size_t>(i0)] + f * c.table[static_cast<size_t>(i1)];
}

std::array<double, 6> SlowDriftTable::wrench(double t, const Eigen::Vector3d &p, double yaw) const {
    const double z = std::clamp(p.z(), -depth_, 0.0);
    Eigen::Matrix<cplx, 6, 1> weighted = Eigen::Matrix<cplx, 6, 1>::Zero();
    cplx plain = 0;
    for (size_t n = 0; n < comp_.size(); ++n) {
        const Component &c = comp_[n];
        const WaveComponent &w = sea_[n];
        const double theta = w.omega * t - c.wave.k * (p.x() * c.cosd + p.y() * c.sind) + w.phase;
        const cplx e = w.amplitude * (c.wave.C(z) / c.c0) * cplx(std::cos(theta), std::sin(theta));
        weighted += at(c, w.direction - yaw).cast<cplx>() * e;
        plain += e;
    }
    std::array<double, 6> out{};
    for (int j = 0; j < 6; ++j)
        out[static_cast<size_t>(j)] = std::real(weighted[j] * std::conj(plain));
    return out;
}

std::array<double, 6> SlowDriftTable::mean(double yaw) const {
    Vector6d m = Vector6d::Zero();
    for (size_t n = 0; n < comp_.size(); ++n)
        m += sea_[n].amplitude * sea_[n].amplitude * at(comp_[n], sea_[n].direction - yaw);
    std::array<double, 6> out{};
    for (int j = 0; j < 6; ++j) out[static_cast<size_t>(j)] = m[j];
    return out;
}

} // namespace undertow::waves
