// An ADCP's velocity profiles as DOLfYN and MHKiT write them in NetCDF:
// vel(dir, range, time) with dir E, N, U..., range in metres from the
// instrument to the centre of each bin, time in s since 1970 (CF units),
// pressure(time) in dbar at the instrument. Each finite (E, N) of each bin
// and ping is a measurement at the bin's depth: the instrument's depth
// (1 dbar = 10^4 Pa / (1025 kg/m³ · 9.80665 m/s²) = 0.9946 m) less the range
// for an upward-looking instrument, plus it for a downward-looking one. Bins
// above the surface are dropped. Up or down: the file's `orientation`
// attribute ("up", "down"), else its orientation matrix (the instrument's z
// axis against the earth's), else an error.
#pragma once

#include <string>

#include "records/current_record.hpp"

namespace undertow::diagnose {

// True when the NetCDF file has DOLfYN's profile layout (vel and range).
bool looks_like_dolfyn_profile(const std::string &path);

CurrentRecord read_dolfyn_profile(const std::string &path);

} // namespace undertow::diagnose
