#include "records/current_record.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "records/csv_table.hpp"
#include "records/dolfyn_profile.hpp"
#include "records/record_limits.hpp"
#include "undertow/currents/netcdf_grid.hpp"
#include "undertow/currents/station_series.hpp"
#include "undertow/sdk/error.hpp"
#include "undertow/sdk/regular_file.hpp"

namespace undertow::diagnose {

namespace {

[[noreturn]] void fail(const std::string &file, const std::string &what) {
    throw Error(ENV_ERROR, file + ": " + what);
}

CurrentRecord read_csv(const std::string &path, std::istream &in) {
    const CsvTable table(path, in,
                         {{"t", "s"},
                          {"x", "m"},
                          {"y", "m"},
                          {"z", "m"},
                          {"u", "m_s"},
                          {"v", "m_s"},
                          {"w", "m_s", false},
                          {"u_std", "m_s", false},
                          {"v_std", "m_s", false}},
                         "t_s,x_m,y_m,z_m,u_m_s,v_m_s[,w_m_s][,u_std_m_s,v_std_m_s]");
    if (table.has("u_std") != table.has("v_std"))
        fail(path, "give the uncertainty of both channels (u_std_m_s and v_std_m_s) or neither");
    const bool stated = table.has("u_std");
    CurrentRecord r;
    r.file = path;
    std::vector<double> *dst[6] = {&r.t, &r.x, &r.y, &r.z, &r.u, &r.v};
    const char *names[6] = {"t", "x", "y", "z", "u", "v"};
    for (size_t i = 0; i < table.size(); ++i) {
        for (int k = 0; k < 6; ++k) dst[k]->push_back(table.number(i, names[k]));
        if (table.has("w")) table.number(i, "w"); // read, so that a bad cell is an error
        if (stated) {
            r.u_std.push_back(table.number(i, "u_std")),
                r.v_std.push_back(table.number(i, "v_std"));
            if (!(r.u_std.back() >= 0))
                table.fail(i, "u_std", "a standard deviation is not negative");
            if (!(r.v_std.back() >= 0))
                table.fail(i, "v_std", "a standard deviation is not negative");
        }
        if (!(r.z.back() >= kRecordZMin && r.z.back() <= kRecordZMax))
            table.fail(i, "z",
                       "a depth must lie between the surface (0) and " +
                           std::to_string(static_cast<int>(kRecordZMin)) + " m (z is up)");
        for (const char *q : {"u", "v"})
            if (!(std::fabs(table.number(i, q)) <= kCurrentSpeedMax))
                table.fail(i, q,
                           std::string("a current of over ") +
                               std::to_string(static_cast<int>(kCurrentSpeedMax)) +
                               " m/s is not a measurement of the ocean");
        // A profile repeats its time at every depth; time never goes back.
        if (r.t.size() > 1 && r.t.back() < r.t[r.t.size() - 2])
            table.fail(i, "t", "times must not decrease");
    }
    return r;
}

// A CF NetCDF grid (a forecast's fields, an HF radar's totals): every
// unmasked cell of every time slice is a measurement, placed in the local
// east-north frame about the grid's centre, times from its first slice.
CurrentRecord read_netcdf(const std::string &path) {
    currents::NetcdfGridOptions o;
    o.path = path;
    const auto first = currents::NetcdfGridReader::first_time(path);
    o.epoch_unix_s = first.value_or(0.0);
    const currents::NetcdfGridReader grid(o);
    const currents::GridAxes &ax = grid.axes();
    CurrentRecord r;
    r.file = path;
    r.epoch_unix_s = o.epoch_unix_s;
    r.has_epoch = first.has_value();
    r.lat_deg = grid.origin().lat0_deg;
    r.has_latitude = true;
    const size_t nz = std::max<size_t>(1, ax.depth_m.size()), ny = ax.y_m.size(),
                 nx = ax.x_m.size();
    const size_t nt = std::max<size_t>(1, ax.time_s.size());
    for (double d : ax.depth_m)
        if (!(-d >= kRecordZMin && -d <= kRecordZMax))
            fail(path, "a depth of " + std::to_string(d) + " m on the grid's depth axis: depths " +
                           "lie between the surface (0) and " +
                           std::to_string(static_cast<int>(-kRecordZMin)) + " m down");
    if (nt * nz > kRecordCellsMax / (ny * nx))
        fail(path, std::to_string(nt) + " times x " + std::to_string(nz) + " depths x " +
                       std::to_string(ny) + " x " + std::to_string(nx) + " cells, more than the " +
                       std::to_string(kRecordCellsMax) + " diagnose looks at");
    for (size_t it = 0; it < nt; ++it) {
        const currents::GridSlice s = grid.read_slice(it);
        const double t = ax.time_s.empty() ? 0.0 : ax.time_s[it];
        for (size_t k = 0; k < nz; ++k)
            for (size_t j = 0; j < ny; ++j)
                for (size_t i = 0; i < nx; ++i) {
                    const size_t c = (k * ny + j) * nx + i;
                    if (!std::isfinite(s.u[c]) || !std::isfinite(s.v[c])) continue;
                    if (r.t.size() == kRecordRowsMax)
                        fail(path, "more than " + std::to_string(kRecordRowsMax) +
                                       " unmasked cells, the most diagnose reads");
                    r.t.push_back(t), r.x.push_back(ax.x_m[i]), r.y.push_back(ax.y_m[j]);
                    r.z.push_back(ax.depth_m.empty() ? 0.0 : -ax.depth_m[k]);
                    r.u.push_back(s.u[c]), r.v.push_back(s.v[c]);
                }
    }
    if (r.t.empty()) fail(path, "every cell of the grid is masked: no measurement");
    return r;
}

bool is_netcdf(std::istream &in) {
    char magic[4] = {0, 0, 0, 0};
    in.read(magic, 4);
    in.clear();
    in.seekg(0);
    return (magic[0] == 'C' && magic[1] == 'D' && magic[2] == 'F') ||
           (magic[0] == '\x89' && magic[1] == 'H' && magic[2] == 'D' && magic[3] == 'F');
}

} // namespace

CurrentRecord read_current_record(const std::string &path) {
    require_regular_file(path, "data file");
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, "cannot read the file");
    if (is_netcdf(in))
        return looks_like_dolfyn_profile(path) ? read_dolfyn_profile(path) : read_netcdf(path);
    const int first = in.peek();
    if (first == '{') {
        const currents::StationRecord s = currents::read_noaa_station_json(path);
        CurrentRecord r;
        r.file = path;
        r.epoch_unix_s = s.unix_s.front();
        r.has_epoch = true;
        r.lat_deg = s.lat_deg;
        r.has_latitude = true;
        for (size_t i = 0; i < s.unix_s.size(); ++i) {
            r.t.push_back(s.unix_s[i] - r.epoch_unix_s);
            r.x.push_back(0), r.y.push_back(0), r.z.push_back(0);
            r.u.push_back(s.east_m_s[i]), r.v.push_back(s.north_m_s[i]);
        }
        return r;
    }
    return read_csv(path, in);
}

} // namespace undertow::diagnose
