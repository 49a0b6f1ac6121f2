// A current measured at one point over time (speed and direction towards,
// irregular times), such as a NOAA CO-OPS current station. As a source it is
// the same at every horizontal position (the station's), scaled by an
// optional depth profile, and interpolated linearly between samples.
#pragma once

#include <string>
#include <vector>

#include "undertow/currents/current_source.hpp"
#include "undertow/currents/depth_profile.hpp"

namespace undertow::currents {

struct StationRecord {
    std::string id, name;
    double lat_deg = 0, lon_deg = 0;
    std::vector<double> unix_s, east_m_s, north_m_s; // sorted by time
    size_t skipped = 0;                              // samples without a partner
};

// NOAA current-station JSON: {"s": {ms: cm/s}, "d": {ms: deg true towards},
// "metadata": {...}}. Throws undertow::Error naming the file and problem.
StationRecord read_noaa_station_json(const std::string &path);

struct StationOptions {
    double epoch_unix_s = 0;
    double max_gap_s = 7200; // longer gaps have no value
    bool clamp_outside = false;
    DepthProfile profile;
};

class StationCurrent final : public CurrentSource {
  public:
    StationCurrent(StationRecord r, StationOptions o);
    void eval(double t, std::span<const double> xyz, std::span<double> uvw,
              std::span<uint8_t> valid) const override;
    std::string describe() const override;
    const StationRecord &record() const { return r_; }

  private:
    StationRecord r_;
    StationOptions o_;
    std::vector<double> t_; // model time of each sample
};

} // namespace undertow::currents
