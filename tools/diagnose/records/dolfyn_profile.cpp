#include "records/dolfyn_profile.hpp"

#include <netcdf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "records/record_limits.hpp"
#include "undertow/currents/time_utc.hpp"
#include "undertow/sdk/error.hpp"
#include "undertow/sdk/netcdf_file.hpp"

namespace undertow::diagnose {

namespace {

constexpr double kMetresPerDbar = 1e4 / (1025.0 * 9.80665);
constexpr double kMostDbar = 12000;

// The whole variable as doubles, its size checked before reading.
std::vector<double> doubles(const NetcdfFile &f, const char *name) {
    size_t total = 1;
    for (const auto &d : f.dims(name)) {
        const size_t n = f.dim_length(d);
        if (n > 0 && total > kRecordCellsMax / n)
            f.fail(name,
                   "has more values than diagnose reads (" + std::to_string(kRecordCellsMax) + ")");
        total *= n;
    }
    std::vector<double> out(total);
    if (total && nc_get_var_double(f.id(), f.var(name), out.data()) != NC_NOERR)
        f.fail(name, "unreadable");
    return out;
}

void expect_dims(const NetcdfFile &f, const char *name, const std::vector<std::string> &want) {
    const std::vector<std::string> have = f.dims(name);
    if (have == want) return;
    std::string h, w;
    for (const auto &d : have) h += (h.empty() ? "" : ", ") + d;
    for (const auto &d : want) w += (w.empty() ? "" : ", ") + d;
    f.fail(name, "has dimensions (" + h + "), expected (" + w + ")");
}

// Values of vel held at once while reading.
constexpr size_t kProfileValuesPerRead = size_t{1} << 21;

} // namespace

bool looks_like_dolfyn_profile(const std::string &path) {
    try {
        const NetcdfFile f(path);
        return f.has("vel") && f.has("range");
    } catch (const Error &) {
        return false; // not for this reader: the grid reader says why
    }
}

CurrentRecord read_dolfyn_profile(const std::string &path) {
    const NetcdfFile f(path);
    const std::vector<std::string> want = {"dir", "range", "time"};
    if (f.dims("vel") != want)
        f.fail("vel", "expected dimensions (dir, range, time), DOLfYN's layout");
    const size_t nd = f.dim_length("dir"), nr = f.dim_length("range"), nt = f.dim_length("time");
    if (nd < 2) f.fail("vel", "needs at least the east and north components");
    // The earth frame, or the velocities are not east and north.
    const std::string frame = f.text_attribute("", "coord_sys");
    if (!frame.empty() && frame != "earth")
        f.fail("vel", "is in the \"" + frame +
                          "\" frame; diagnose needs earth (ENU) velocities: rotate them "
                          "(dolfyn.rotate2(ds, 'earth'))");
    // Every variable indexed by a dimension must lie on exactly that one: a
    // range on a shorter dimension than vel's was read past its end.
    expect_dims(f, "range", {"range"});
    expect_dims(f, "time", {"time"});
    const std::vector<double> range = doubles(f, "range");
    const std::vector<double> time = doubles(f, "time");
    const std::string units = f.text_attribute("time", "units");
    if (units.rfind("seconds since 1970-01-01", 0) != 0)
        f.fail("time", "units \"" + units + "\": expected seconds since 1970-01-01");
    if (!f.has("pressure")) f.fail("pressure", "missing: the instrument's depth is not known");
    expect_dims(f, "pressure", {"time"});
    const std::vector<double> pressure = doubles(f, "pressure");
    const std::string punits = f.text_attribute("pressure", "units");
    if (punits != "dbar") f.fail("pressure", "units \"" + punits + "\": expected dbar");

    // Up or down.
    double up = 0;
    const std::string orientation = f.text_attribute("", "orientation");
    if (orientation == "up") {
        up = 1;
    } else if (orientation == "down") {
        up = -1;
    } else if (f.has("orientmat") && f.dims("orientmat").size() == 3 &&
               f.dims("orientmat")[2] == "time") {
        const std::vector<double> m = doubles(f, "orientmat");
        const size_t n3 = f.dim_length(f.dims("orientmat")[0]),
                     n2 = f.dim_length(f.dims("orientmat")[1]);
        if (n3 != 3 || n2 != 3 || f.dim_length("time") != nt)
            f.fail("orientmat", "expected 3 x 3 per time");
        double s = 0;
        for (size_t t = 0; t < nt; ++t) s += m[(2 * 3 + 2) * nt + t];
        up = s > 0 ? 1 : -1;
    } else {
        f.fail("", "orientation \"" + orientation +
                       "\" and no orientation matrix: cannot tell an upward- from a "
                       "downward-looking instrument");
    }

    CurrentRecord r;
    r.file = path;
    double first = std::numeric_limits<double>::infinity();
    for (double t : time)
        if (std::isfinite(t)) first = std::min(first, t);
    if (!std::isfinite(first)) f.fail("time", "no finite time");
    r.epoch_unix_s = first, r.has_epoch = true;
    double depth_sum = 0;
    size_t depth_count = 0;
    for (size_t i = 0; i < pressure.size(); ++i) {
        const double p = pressure[i];
        if (!std::isfinite(p)) continue;
        // The deepest ocean is under 11 000 m: about 11 300 dbar.
        if (p < -20 || p > kMostDbar)
            f.fail("pressure", "value " + std::to_string(p) + " dbar at index " +
                                   std::to_string(i) + " is outside -20 to " +
                                   std::to_string(static_cast<int>(kMostDbar)) + " dbar");
        depth_sum += p * kMetresPerDbar, ++depth_count;
    }
    if (!depth_count) f.fail("pressure", "no finite value");
    r.instrument_depth_m = depth_sum / static_cast<double>(depth_count);
    r.upward_looking = up > 0;
    if (up > 0) r.seabed_depth_m = r.instrument_depth_m; // a bottom-mounted profiler's
    // vel read a block of pings at a time (east and north only), so that
    // memory follows what is kept, and the measurements counted as they are
    // kept: a million bins of 60 pings reached 3.5 GB and std::bad_alloc.
    const size_t block = std::max<size_t>(1, kProfileValuesPerRead / (2 * std::max<size_t>(nr, 1)));
    std::vector<double> vel;
    size_t block_start = 0;
    double last_time = std::numeric_limits<double>::quiet_NaN();
    if (nr > 0 && nt > kRecordCellsMax / nr)
        f.fail("vel", "has more than " + std::to_string(kRecordCellsMax) +
                          " bins x pings, the most diagnose looks at");
    for (size_t t = 0; t < nt; ++t) {
        if (t == 0 || t >= block_start + block) {
            block_start = t;
            const size_t count = std::min(block, nt - t);
            vel.assign(2 * nr * count, 0.0);
            const size_t start[3] = {0, 0, t}, counts[3] = {2, nr, count};
            if (nr &&
                nc_get_vara_double(f.id(), f.var("vel"), start, counts, vel.data()) != NC_NOERR)
                f.fail("vel", "unreadable");
        }
        const size_t bt = std::min(block, nt - block_start), tt = t - block_start;
        if (!std::isfinite(time[t])) continue;
        // Against the last finite time, so that a NaN between two pings does
        // not hide a step backwards.
        if (std::isfinite(last_time) && !(time[t] > last_time))
            f.fail("time", "times must increase (at index " + std::to_string(t) + ")");
        last_time = time[t];
        // The bins stay where the mean depth puts them: the pressure's
        // ping-to-ping changes are the waves above a fixed instrument.
        for (size_t k = 0; k < nr; ++k) {
            const double u = vel[(0 * nr + k) * bt + tt], v = vel[(1 * nr + k) * bt + tt];
            const double z = -(r.instrument_depth_m - up * range[k]);
            if (!std::isfinite(u) || !std::isfinite(v) || !(z < 0)) continue;
            if (!(std::fabs(u) <= kCurrentSpeedMax && std::fabs(v) <= kCurrentSpeedMax))
                f.fail("vel", "a current of over " +
                                  std::to_string(static_cast<int>(kCurrentSpeedMax)) +
                                  " m/s (bin " + std::to_string(k) + ", ping " + std::to_string(t) +
                                  ") is not a measurement of the ocean");
            if (r.t.size() >= kRecordRowsMax)
                f.fail("vel", "holds more than " + std::to_string(kRecordRowsMax) +
                                  " measurements, the most diagnose reads");
            r.t.push_back(time[t] - first), r.x.push_back(0), r.y.push_back(0);
            r.z.push_back(z), r.u.push_back(u), r.v.push_back(v);
        }
    }
    if (r.t.empty()) f.fail("vel", "no finite east and north velocity below the surface");
    return r;
}

} // namespace undertow::diagnose
