// Currents on a rectilinear grid in x, y, depth and time, interpolated
// trilinearly in space and linearly (or Catmull-Rom cubically) in time.
// Time slices are read on demand from a GridReader and kept in a small
// window cache, so memory is bounded by the window, not the record.
#pragma once

#include <cmath>
#include <limits>

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "undertow/currents/current_source.hpp"

namespace undertow::currents {

struct GridAxes {
    std::vector<double> x_m, y_m; // world ENU of the grid columns and rows, ascending
    std::vector<double> depth_m;  // positive down, ascending; empty: the same at every depth
    std::vector<double> time_s;   // model time of each slice, ascending; one slice: held
};

// One time slice: u and v (and w, possibly empty) as [depth][y][x], NaN where
// masked.
struct GridSlice {
    std::vector<float> u, v, w;
};

// Faster than any ocean current by far, slower than any fill value: a value
// beyond it is no measurement (a fill the file does not declare, an
// overflowing scale_factor, 1e39 narrowed to float infinity).
inline constexpr double kGridVelocityMax_m_s = 100.0;

// A velocity as a slice stores it: NaN (masked) unless finite and within
// kGridVelocityMax_m_s, so that no infinity reaches the interpolation, where
// even a corner of weight 0 would make the result NaN.
inline float stored_velocity(double v_m_s) {
    return std::fabs(v_m_s) <= kGridVelocityMax_m_s ? static_cast<float>(v_m_s)
                                                    : std::numeric_limits<float>::quiet_NaN();
}

class GridReader {
  public:
    virtual ~GridReader() = default;
    virtual const GridAxes &axes() const = 0;
    virtual GridSlice read_slice(size_t time_index) const = 0; // throws undertow::Error
    virtual std::string describe() const = 0;
};

enum class OutsidePolicy { Discard, Clamp, Fallback };
enum class MaskedPolicy { Discard, Nearest, Fallback };
enum class TimeInterpolation { Linear, Cubic };

struct GridOptions {
    OutsidePolicy outside = OutsidePolicy::Discard;      // beyond x, y or depth
    OutsidePolicy outside_time = OutsidePolicy::Discard; // before or after the record
    MaskedPolicy masked = MaskedPolicy::Discard;         // land and fill values
    TimeInterpolation time = TimeInterpolation::Linear;
    size_t cache_slices = 4;
};

class GriddedCurrent final : public CurrentSource {
  public:
    GriddedCurrent(std::unique_ptr<GridReader> reader, GridOptions options,
                   std::unique_ptr<CurrentSource> fallback = nullptr);

    void eval(double t, std::span<const double> xyz, std::span<double> uvw,
              std::span<uint8_t> valid) const override;
    std::string describe() const override;

    const GridAxes &axes() const { return reader_->axes(); }
    size_t slices_read() const; // cache misses so far
    size_t cache_bytes() const; // bytes held by cached slices now

  private:
    std::shared_ptr<const GridSlice> slice(size_t index) const;

    std::unique_ptr<GridReader> reader_;
    GridOptions opt_;
    std::unique_ptr<CurrentSource> fallback_;
    size_t nx_, ny_, nz_;
    double inv_dx_ = 0, inv_dy_ = 0; // > 0 on uniform axes

    struct Entry {
        size_t index;
        uint64_t stamp;
        std::shared_ptr<const GridSlice> slice;
    };
    mutable std::mutex mutex_;
    mutable std::vector<Entry> cache_;
    mutable uint64_t clock_ = 0;
    mutable size_t misses_ = 0;
};

} // namespace undertow::currents
