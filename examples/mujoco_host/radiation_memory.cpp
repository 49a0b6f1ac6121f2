#include "radiation_memory.hpp"

#include <cstddef>

namespace undertow::mujoco_host {

RadiationMemory::RadiationMemory(std::vector<double> kernel, double dt)
    : kernel_(std::move(kernel)), dt_(dt), n_(kernel_.size() / 36) {}

std::array<double, 6> RadiationMemory::push(const std::array<double, 6> &nu) {
    std::array<double, 6> f{};
    if (n_ == 0) return f;
    history_.push_front(nu);
    if (history_.size() > n_) history_.pop_back();
    for (size_t j = 0; j < history_.size(); ++j) {
        const double w = (j == 0 || j + 1 == n_) ? 0.5 * dt_ : dt_;
        const double *k = &kernel_[36 * j];
        const auto &v = history_[j];
        for (int r = 0; r < 6; ++r) {
            double s = 0;
            for (int c = 0; c < 6; ++c) s += k[6 * r + c] * v[c];
            f[r] -= w * s;
        }
    }
    return f;
}

} // namespace undertow::mujoco_host
