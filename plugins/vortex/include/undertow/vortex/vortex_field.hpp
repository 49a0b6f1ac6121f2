// The layered Lamb-Oseen vortex field in space, depth and time.
#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <utility>
#include <vector>

#include "undertow/vortex/forecast_noise.hpp"
#include "undertow/vortex/vortex_kernel.hpp"
#include "undertow/vortex/vortex_params.hpp"

namespace undertow::vortex {

// One vortex before time evolution: its place in the layer stack.
struct Vortex {
    double x, y;     // m, world ENU
    double strength; // |Γ|, m²/s
    double sign;     // +1 counter-clockwise, -1 clockwise
    double core;     // δ, m
};

// All layers at one instant, ready for the kernel.
struct FieldState {
    std::vector<LayerSoA> layers;
};

class VortexField {
  public:
    static constexpr double kMaxAbsTime_s = 1e15; // about 30 million years either way

    explicit VortexField(const VortexFieldParams &p);

    // Velocity (world ENU, m/s) at n points xyz (3n, world ENU, m); w = 0.
    // Throws undertow::Error when |t| > kMaxAbsTime_s.
    void velocity(double t, std::span<const double> xyz, std::span<double> uvw) const;
    // du/dx du/dy dv/dx dv/dy per point (4n, 1/s).
    void gradient(double t, std::span<const double> xyz, std::span<double> grad) const;

    const VortexFieldParams &params() const { return p_; }
    int vortex_count() const { return count_; }
    // Layer k's vortices at time t, after time evolution (for figures, tests).
    std::vector<Vortex> vortices_at(int layer, double t) const;
    const std::vector<Vortex> &base_layer(int k) const { return base_[k]; }

    // Bytes held by the model, caches at their full size included.
    size_t footprint_bytes() const;

  private:
    struct Perturbation {
        double dx, dy, dstrength, dcore;
    };
    Perturbation perturbation(int i, double t) const;
    std::vector<Perturbation> perturbations(double t) const; // of every vortex, at t
    std::vector<Vortex> evolved(int layer, const std::vector<Perturbation> &d) const;
    std::shared_ptr<const FieldState> state_at(double t) const;
    std::shared_ptr<const FieldState> build_state(double t) const;
    uint64_t cache_key(double t) const;
    uint64_t morton_key(const Vortex &v) const;
    std::pair<int, double> layer_pair(double z) const;

    VortexFieldParams p_;
    int count_ = 0;
    std::vector<std::vector<Vortex>> base_; // [layer][vortex]
    std::vector<double> knot_phase_;        // per vortex, in periods
    ForecastNoiseField noise_;

    struct CacheEntry {
        uint64_t key = 0;
        uint64_t stamp = 0;
        std::shared_ptr<const FieldState> state;
    };
    mutable std::mutex cache_mutex_;
    mutable std::vector<CacheEntry> cache_;
    mutable uint64_t clock_ = 0;
};

// Folds x into [lo, hi] by reflection at the ends (a random walk that meets
// a wall bounces back), so parameters stay in their configured ranges.
double reflect_into(double x, double lo, double hi);

} // namespace undertow::vortex
