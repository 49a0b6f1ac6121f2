// A current model as a weighted sum of sources, each with an optional
// region (a box in world ENU with a smooth taper) and time window.
#pragma once

#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "undertow/currents/current_source.hpp"

namespace undertow::currents {

struct Region {
    double lo[3] = {-INFINITY, -INFINITY, -INFINITY}, hi[3] = {INFINITY, INFINITY, INFINITY};
    double taper_m = 0.0; // the weight ramps from 0 at an edge to 1 this far inside (C1)
    double factor(const double p[3]) const;
    bool unbounded() const; // factor 1 everywhere
};

struct TimeWindow {
    double start_s = -INFINITY, end_s = INFINITY, ramp_s = 0.0;
    double factor(double t) const;
};

struct Term {
    std::unique_ptr<CurrentSource> source;
    double weight = 1.0;
    Region region;
    TimeWindow window;
};

class ComposedCurrent final : public CurrentSource {
  public:
    explicit ComposedCurrent(std::vector<Term> terms) : terms_(std::move(terms)) {}
    void eval(double t, std::span<const double> xyz, std::span<double> uvw,
              std::span<uint8_t> valid) const override;
    std::string describe() const override;
    const std::vector<Term> &terms() const { return terms_; }

  private:
    std::vector<Term> terms_;
};

} // namespace undertow::currents
