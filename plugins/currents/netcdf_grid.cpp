#include "undertow/currents/netcdf_grid.hpp"

#include <netcdf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <mutex>
#include <vector>

#include "undertow/currents/time_utc.hpp"
#include "undertow/sdk/error.hpp"
#include "undertow/sdk/netcdf_header_check.hpp"
#include "undertow/sdk/netcdf_lock.hpp"
#include "undertow/sdk/netcdf_probe.hpp"
#include "undertow/sdk/regular_file.hpp"

namespace undertow::currents {

namespace {

constexpr size_t kMaxAxisLength = 10000000;  // entries of one coordinate axis
constexpr size_t kMaxSliceValues = 64000000; // values of one component in one time slice

std::string lower(std::string s) {
    for (char &c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::optional<std::string> text_att(int nc, int var, const char *name) {
    nc_type type;
    size_t len = 0;
    if (nc_inq_att(nc, var, name, &type, &len) != NC_NOERR || type != NC_CHAR || len > 4096)
        return std::nullopt;
    std::string s(len, '\0');
    if (nc_get_att_text(nc, var, name, s.data()) != NC_NOERR) return std::nullopt;
    while (!s.empty() && (s.back() == '\0' || s.back() == ' ')) s.pop_back();
    return s;
}

std::optional<double> num_att(int nc, int var, const char *name, size_t index = 0) {
    nc_type type;
    size_t len = 0;
    if (nc_inq_att(nc, var, name, &type, &len) != NC_NOERR || type == NC_CHAR ||
        type == NC_STRING || len <= index || len > 64)
        return std::nullopt;
    std::vector<double> v(len);
    if (nc_get_att_double(nc, var, name, v.data()) != NC_NOERR) return std::nullopt;
    return v[index];
}

std::string var_name(int nc, int var) {
    char name[NC_MAX_NAME + 1] = {};
    nc_inq_varname(nc, var, name);
    return name;
}

// Velocity units to m/s.
std::optional<double> velocity_unit_scale(const std::string &raw) {
    const std::string u = lower(raw);
    if (u == "m/s" || u == "m s-1" || u == "m.s-1" || u == "m s^-1" || u == "meter/second" ||
        u == "meters/second" || u == "metres/second" || u == "m sec-1" || u == "meter second-1")
        return 1.0;
    if (u == "cm/s" || u == "cm s-1" || u == "cm.s-1" || u == "centimeters/second") return 0.01;
    if (u == "mm/s" || u == "mm s-1") return 0.001;
    if (u == "knots" || u == "knot" || u == "kt" || u == "kn") return 0.514444;
    return std::nullopt;
}

} // namespace

std::optional<double> NetcdfGridReader::first_time(const std::string &path) {
    try {
        NetcdfGridOptions o;
        o.path = path;
        NetcdfGridReader r(o);
        return r.first_time_unix_s();
    } catch (...) {
        return std::nullopt;
    }
}

namespace {

Error nc_error(const std::string &path, const std::string &what) {
    return Error(ENV_ERROR, "NetCDF file '" + path + "': " + what);
}

std::optional<double> default_fill(int ncid, int varid) {
    nc_type type = NC_NAT;
    if (nc_inq_vartype(ncid, varid, &type) != NC_NOERR) return std::nullopt;
    switch (type) {
    case NC_BYTE:
        return NC_FILL_BYTE;
    case NC_SHORT:
        return NC_FILL_SHORT;
    case NC_INT:
        return NC_FILL_INT;
    case NC_FLOAT:
        return NC_FILL_FLOAT;
    case NC_DOUBLE:
        return NC_FILL_DOUBLE;
    case NC_UBYTE:
        return NC_FILL_UBYTE;
    case NC_USHORT:
        return NC_FILL_USHORT;
    case NC_UINT:
        return NC_FILL_UINT;
    default:
        return std::nullopt;
    }
}

// A velocity variable: the name set in the configuration, then the CF
// standard_name, then the long_name, then the usual short names.
NetcdfVariable find_velocity(int ncid, const std::string &path, const std::string &forced,
                             const char *dir, const std::vector<std::string> &stds,
                             const std::vector<std::string> &names, bool required) {
    const auto fail = [&](const std::string &what) { return nc_error(path, what); };
    int nvars = 0;
    nc_inq_nvars(ncid, &nvars);
    NetcdfVariable v;
    if (!forced.empty()) {
        if (nc_inq_varid(ncid, forced.c_str(), &v.id) != NC_NOERR)
            throw fail("no variable named '" + forced + "' (set in the configuration)");
        v.found_by = "name set in the configuration";
    }
    for (int i = 0; i < nvars && v.id < 0; ++i)
        if (auto s = text_att(ncid, i, "standard_name"))
            for (const auto &want : stds)
                if (lower(*s) == want) {
                    v.id = i;
                    v.found_by = "standard_name " + *s;
                }
    for (int i = 0; i < nvars && v.id < 0; ++i)
        if (auto s = text_att(ncid, i, "long_name")) {
            const std::string l = lower(*s);
            if (l.find(dir) != std::string::npos && l.find("velocity") != std::string::npos &&
                l.find("error") == std::string::npos &&
                l.find("uncertainty") == std::string::npos) {
                v.id = i;
                v.found_by = "long_name \"" + *s + "\"";
            }
        }
    for (const auto &nm : names)
        if (v.id < 0 && nc_inq_varid(ncid, nm.c_str(), &v.id) == NC_NOERR)
            v.found_by = "name";
        else if (v.id < 0)
            v.id = -1;
    if (v.id < 0) {
        if (!required) return v;
        throw fail(std::string("no ") + dir +
                   " velocity variable (looked for standard_name, long_name "
                   "and the names " +
                   [&] {
                       std::string s;
                       for (auto &n : names) s += n + " ";
                       return s;
                   }() +
                   ")");
    }
    v.name = var_name(ncid, v.id);
    v.scale = num_att(ncid, v.id, "scale_factor").value_or(1.0);
    v.offset = num_att(ncid, v.id, "add_offset").value_or(0.0);
    v.fill = num_att(ncid, v.id, "_FillValue");
    // Without _FillValue, values never written hold the library's default
    // fill for the type (9.97e36 for floats), which is data to no reader.
    if (!v.fill) v.fill = default_fill(ncid, v.id);
    v.missing = num_att(ncid, v.id, "missing_value");
    v.valid_min = num_att(ncid, v.id, "valid_min");
    v.valid_max = num_att(ncid, v.id, "valid_max");
    if (!v.valid_min && num_att(ncid, v.id, "valid_range", 1)) {
        v.valid_min = num_att(ncid, v.id, "valid_range", 0);
        v.valid_max = num_att(ncid, v.id, "valid_range", 1);
    }
    if (auto units = text_att(ncid, v.id, "units")) {
        auto sc = velocity_unit_scale(*units);
        if (!sc)
            throw fail("variable '" + v.name + "' has units \"" + *units +
                       "\", not a velocity Undertow knows (m/s, cm/s, mm/s, knots)");
        v.unit_scale = *sc;
    } else {
        v.found_by += "; no units attribute, taken as m/s";
    }
    return v;
}

// A dimension's coordinate variable, its name and values, checked for length
// before anything is allocated (a header may claim anything: fuzz_files).
std::pair<std::string, std::vector<double>> read_coordinate(int ncid, const std::string &path,
                                                            int dim, const std::string &forced) {
    const auto fail = [&](const std::string &what) { return nc_error(path, what); };
    char dname[NC_MAX_NAME + 1] = {};
    size_t len = 0;
    nc_inq_dim(ncid, dim, dname, &len);
    std::string name = forced.empty() ? dname : forced;
    if (len > kMaxAxisLength)
        throw fail("dimension '" + std::string(dname) + "' has " + std::to_string(len) +
                   " entries, more than the limit of " + std::to_string(kMaxAxisLength));
    int cid = -1;
    if (nc_inq_varid(ncid, name.c_str(), &cid) != NC_NOERR)
        throw fail("dimension '" + std::string(dname) + "' has no coordinate variable");
    std::vector<double> vals(len);
    if (len > 0 && nc_get_var_double(ncid, cid, vals.data()) != NC_NOERR)
        throw fail("cannot read coordinate '" + name + "'");
    for (double x : vals)
        if (!std::isfinite(x)) throw fail("coordinate '" + name + "' has a non-finite value");
    return {name, vals};
}

// Makes a coordinate ascending; true when the file stores it descending.
bool make_ascending(std::vector<double> &a, const std::string &name, const std::string &path) {
    const auto fail = [&](const std::string &what) { return nc_error(path, what); };
    if (a.size() < 2) return false;
    const bool desc = a[1] < a[0];
    if (desc) std::reverse(a.begin(), a.end());
    for (size_t i = 1; i < a.size(); ++i)
        if (!(a[i] > a[i - 1])) throw fail("coordinate '" + name + "' is not strictly monotonic");
    return desc;
}

// The time axis in Unix seconds, from CF units "<unit> since <date>" on the
// standard calendar, increasing.
std::vector<double> read_times_unix(int ncid, const std::string &path, int dim,
                                    const std::string &forced) {
    const auto fail = [&](const std::string &what) { return nc_error(path, what); };
    auto [tn, tv] = read_coordinate(ncid, path, dim, forced);
    int cid = -1;
    nc_inq_varid(ncid, tn.c_str(), &cid);
    const auto units = text_att(ncid, cid, "units");
    if (!units) throw fail("time '" + tn + "' has no units");
    const auto cf = parse_cf_time_unit(*units);
    if (!cf)
        throw fail("time '" + tn + "' has units \"" + *units + "\", not \"<unit> since <date>\"");
    const std::string cal = lower(text_att(ncid, cid, "calendar").value_or("standard"));
    if (cal != "standard" && cal != "gregorian" && cal != "proleptic_gregorian")
        throw fail("time '" + tn + "' uses the calendar \"" + cal +
                   "\"; only standard/gregorian is supported");
    std::vector<double> times_unix;
    for (double x : tv) {
        const double u = cf->reference_unix_s + x * cf->seconds_per_unit;
        if (!(std::fabs(u) <= 1e15))
            throw fail("time '" + tn + "' has a value beyond +-1e15 s from 1970");
        times_unix.push_back(u);
    }
    for (size_t i = 1; i < times_unix.size(); ++i)
        if (!(times_unix[i] > times_unix[i - 1])) throw fail("time '" + tn + "' is not increasing");
    return times_unix;
}

} // namespace

NetcdfGridReader::NetcdfGridReader(const NetcdfGridOptions &o) : path_(o.path) {
    require_regular_file(path_, "NetCDF file");
    {
        std::string why;
        if (!check_classic_netcdf_header(path_, why))
            throw Error(ENV_ERROR, "NetCDF file '" + path_ + "': " + why);
    }
    contained_ = std::make_unique<ContainedNetcdf>(path_);
    if (contained_->copied()) {
        std::string why;
        if (!check_classic_netcdf_header(contained_->open_path(), why))
            throw Error(ENV_ERROR, "NetCDF file '" + path_ + "': its copy: " + why);
    }
    std::lock_guard lock(netcdf_mutex());
    auto fail = [&](const std::string &what) -> Error {
        return Error(ENV_ERROR, "NetCDF file '" + path_ + "': " + what);
    };
    int st = nc_open(contained_->open_path().c_str(), NC_NOWRITE, &ncid_);
    if (st != NC_NOERR) {
        ncid_ = -1;
        throw fail(nc_strerror(st));
    }
    struct Closer {
        NetcdfGridReader *r;
        bool armed = true;
        ~Closer() {
            if (armed && r->ncid_ >= 0) nc_close(r->ncid_), r->ncid_ = -1;
        }
    } closer{this};

    auto find_velocity = [&](const std::string &forced, const char *dir,
                             const std::vector<std::string> &stds,
                             const std::vector<std::string> &names, bool required) {
        return undertow::currents::find_velocity(ncid_, path_, forced, dir, stds, names, required);
    };
    u_ = find_velocity(o.u, "eastward",
                       {"eastward_sea_water_velocity", "surface_eastward_sea_water_velocity",
                        "sea_water_x_velocity", "eastward_sea_water_velocity_assuming_no_tide"},
                       {"water_u", "u", "uo", "uvel", "U", "east_vel"}, true);
    v_ = find_velocity(o.v, "northward",
                       {"northward_sea_water_velocity", "surface_northward_sea_water_velocity",
                        "sea_water_y_velocity", "northward_sea_water_velocity_assuming_no_tide"},
                       {"water_v", "v", "vo", "vvel", "V", "north_vel"}, true);
    if (!o.w.empty()) w_ = find_velocity(o.w, "upward", {"upward_sea_water_velocity"}, {}, true);

    // Dimensions of u: [time] [depth] lat lon, the last fastest.
    int dims[NC_MAX_VAR_DIMS], vdims[NC_MAX_VAR_DIMS];
    nc_inq_varndims(ncid_, u_.id, &ndims_);
    int vnd = 0;
    nc_inq_varndims(ncid_, v_.id, &vnd);
    if (ndims_ < 2 || ndims_ > 4)
        throw fail("variable '" + u_.name + "' has " + std::to_string(ndims_) +
                   " dimensions; expected 2 to 4");
    nc_inq_vardimid(ncid_, u_.id, dims);
    nc_inq_vardimid(ncid_, v_.id, vdims);
    if (vnd != ndims_ || !std::equal(dims, dims + ndims_, vdims))
        throw fail("'" + u_.name + "' and '" + v_.name + "' do not share their dimensions");

    auto coord = [&](int dim, const std::string &forced) {
        return read_coordinate(ncid_, path_, dim, forced);
    };
    auto ascending = [&](std::vector<double> &a, const std::string &name) {
        return make_ascending(a, name, path_);
    };
    auto [lon_name, lon] = coord(dims[ndims_ - 1], o.lon);
    auto [lat_name, lat] = coord(dims[ndims_ - 2], o.lat);
    for (double x : lat)
        if (x < -90 || x > 90) throw fail("latitude '" + lat_name + "' outside [-90, 90]");
    flip_lon_ = ascending(lon, lon_name);
    flip_lat_ = ascending(lat, lat_name);
    nx_ = lon.size();
    ny_ = lat.size();

    int next = ndims_ - 3;
    std::vector<double> depth;
    // Depth positive down and ascending, whatever the file's convention.
    auto read_depth = [&](int dim) {
        auto [dn, d] = coord(dim, o.depth);
        int cid = -1;
        nc_inq_varid(ncid_, dn.c_str(), &cid);
        if (lower(text_att(ncid_, cid, "positive").value_or("down")) == "up")
            for (double &x : d) x = -x;
        flip_depth_ = ascending(d, dn);
        depth = d;
        nz_ = d.size();
        has_depth_dim_ = true;
    };
    if (next >= 0 && ndims_ == 4) {
        read_depth(dims[next]);
        next--;
    } else if (ndims_ == 3) {
        // One of time or depth: decide by the coordinate's units.
        char dname[NC_MAX_NAME + 1] = {};
        nc_inq_dimname(ncid_, dims[0], dname);
        int cid = -1;
        std::string units;
        if (nc_inq_varid(ncid_, dname, &cid) == NC_NOERR)
            units = text_att(ncid_, cid, "units").value_or("");
        if (units.find(" since ") == std::string::npos) {
            read_depth(dims[0]);
            next = -1;
        } else {
            next = 0;
        }
    }
    std::vector<double> times_unix = {0.0};
    if (next == 0) {
        times_unix = read_times_unix(ncid_, path_, dims[0], o.time);
        has_time_dim_ = true;
        nt_ = times_unix.size();
    }
    if (nt_ == 0) throw fail("the time axis is empty");
    if (nx_ == 0 || ny_ == 0 || nz_ == 0) throw fail("a spatial axis is empty");
    if (nx_ * ny_ > kMaxSliceValues / nz_)
        throw fail("one time slice has " + std::to_string(nx_) + " x " + std::to_string(ny_) +
                   " x " + std::to_string(nz_) + " values, more than the limit of " +
                   std::to_string(kMaxSliceValues));
    first_time_unix_ = times_unix.front();

    origin_ = o.origin ? *o.origin
                       : LocalTangentPlane(0.5 * (lat.front() + lat.back()),
                                           0.5 * (lon.front() + lon.back()));
    for (double x : lon) axes_.x_m.push_back(origin_.east_m(x));
    for (double y : lat) axes_.y_m.push_back(origin_.north_m(y));
    for (size_t i = 1; i < axes_.x_m.size(); ++i)
        if (!(axes_.x_m[i] > axes_.x_m[i - 1]))
            throw fail("longitudes wrap inside the grid; not supported");
    if (nz_ > 1) axes_.depth_m = depth;
    for (double t : times_unix) axes_.time_s.push_back(t - o.epoch_unix_s);

    description_ =
        "NetCDF '" + path_ + "': u = '" + u_.name + "' (" + u_.found_by + "), v = '" + v_.name +
        "' (" + v_.found_by + "), " + std::to_string(nx_) + " x " + std::to_string(ny_) +
        (nz_ > 1 ? " x " + std::to_string(nz_) + " depths"
                 : ", no depth axis (same at all depths)") +
        ", " + std::to_string(nt_) + " times from " + format_iso8601_utc(first_time_unix_);
    closer.armed = false;
}

NetcdfGridReader::~NetcdfGridReader() {
    std::lock_guard lock(netcdf_mutex());
    if (ncid_ >= 0) nc_close(ncid_);
}

void NetcdfGridReader::read_var(const Var &v, size_t it, std::vector<float> &out) const {
    size_t start[4] = {0, 0, 0, 0}, count[4] = {1, 1, 1, 1};
    int d = 0;
    if (has_time_dim_) start[d] = it, count[d] = 1, ++d;
    if (has_depth_dim_) count[d] = nz_, ++d;
    count[d] = ny_;
    count[d + 1] = nx_;
    std::vector<float> raw(nz_ * ny_ * nx_);
    int st;
    {
        std::lock_guard lock(netcdf_mutex());
        st = nc_get_vara_float(ncid_, v.id, start, count, raw.data());
    }
    if (st != NC_NOERR)
        throw Error(ENV_ERROR, "NetCDF file '" + path_ + "': reading '" + v.name +
                                   "' at time index " + std::to_string(it) + ": " +
                                   nc_strerror(st));
    out.assign(raw.size(), 0.0f);
    const float nanf = std::numeric_limits<float>::quiet_NaN();
    // CF: fill, missing and valid range apply to the packed (raw) values.
    auto is_missing = [&](float r) {
        const double x = r;
        if (!std::isfinite(x)) return true;
        if (v.fill && (x == static_cast<float>(*v.fill))) return true;
        if (v.missing && (x == static_cast<float>(*v.missing))) return true;
        if (v.valid_min && x < *v.valid_min) return true;
        if (v.valid_max && x > *v.valid_max) return true;
        return false;
    };
    for (size_t k = 0; k < nz_; ++k)
        for (size_t j = 0; j < ny_; ++j)
            for (size_t i = 0; i < nx_; ++i) {
                const size_t kk = flip_depth_ ? nz_ - 1 - k : k, jj = flip_lat_ ? ny_ - 1 - j : j,
                             ii = flip_lon_ ? nx_ - 1 - i : i;
                const float r = raw[(kk * ny_ + jj) * nx_ + ii];
                out[(k * ny_ + j) * nx_ + i] =
                    is_missing(r) ? nanf : stored_velocity((r * v.scale + v.offset) * v.unit_scale);
            }
}

GridSlice NetcdfGridReader::read_slice(size_t it) const {
    if (it >= nt_) throw Error(ENV_ERROR, "NetCDF file '" + path_ + "': time index out of range");
    GridSlice s;
    read_var(u_, it, s.u);
    read_var(v_, it, s.v);
    if (w_.id >= 0) read_var(w_, it, s.w);
    return s;
}

} // namespace undertow::currents
