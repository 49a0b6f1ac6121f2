// Current measurements for undertow diagnose: a CSV with the header
// t_s,x_m,y_m,z_m,u_m_s,v_m_s[,w_m_s][,u_std_m_s,v_std_m_s] (world ENU, the
// last two the measurement's own standard deviation; times in s from the
// model's epoch, never decreasing: a profile repeats its time at each
// depth), a NOAA current-station JSON, a CF NetCDF grid, or an ADCP's
// profiles in DOLfYN's NetCDF (records/dolfyn_profile.hpp). Every problem is an
// undertow::Error naming the file, and the row and column where there is one.
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace undertow::diagnose {

struct CurrentRecord {
    std::string file;
    std::vector<double> t, x, y, z, u, v; // s, m, m/s
    // The measurement's own standard deviation per sample, when the file
    // states it (u_std_m_s, v_std_m_s); empty otherwise.
    std::vector<double> u_std, v_std;
    double epoch_unix_s = 0; // what t = 0 is (NOAA: the first sample)
    bool has_epoch = false;
    double lat_deg = 0;
    bool has_latitude = false;
    // A profiler's: where it sits, which way it looks, and the sea floor
    // (NaN: not known).
    double instrument_depth_m = NAN;
    bool upward_looking = false;
    double seabed_depth_m = NAN;
    size_t size() const { return t.size(); }
};

// Chooses the reader by content: a NetCDF signature starts a CF grid (every
// unmasked cell of every slice a measurement, in the local east-north frame
// about the grid's centre), '{' a NOAA JSON, anything else a CSV.
CurrentRecord read_current_record(const std::string &path);

} // namespace undertow::diagnose
