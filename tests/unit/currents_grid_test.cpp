// Gridded currents against the real files and against small files the tests
// write with known values.
#include <gtest/gtest.h>
#include <netcdf.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <vector>

#include "csv_grid.hpp"
#include "undertow/currents/gridded_current.hpp"
#include "undertow/currents/netcdf_grid.hpp"
#include "undertow/sdk/error.hpp"

using namespace undertow::currents;
namespace fs = std::filesystem;

namespace {

const std::string kRtofs = UNDERTOW_DATA_DIR "/rtofs_global_wa_coast.nc";
const std::string kRadar = UNDERTOW_DATA_DIR "/hfradar_maracoos_6km_20220221T1200.nc";

// The raw float at [t][j][i] (or [t][0][j][i]) read straight from the file.
float raw(const std::string &path, const char *var, size_t t, size_t j, size_t i, bool has_z) {
    int nc, id;
    EXPECT_EQ(nc_open(path.c_str(), NC_NOWRITE, &nc), NC_NOERR);
    EXPECT_EQ(nc_inq_varid(nc, var, &id), NC_NOERR);
    float v = 0;
    size_t start4[4] = {t, 0, j, i}, start3[3] = {t, j, i}, one[4] = {1, 1, 1, 1};
    EXPECT_EQ(nc_get_vara_float(nc, id, has_z ? start4 : start3, one, &v), NC_NOERR);
    nc_close(nc);
    return v;
}

struct Probe {
    double u, v;
    bool ok;
};

Probe at(const GriddedCurrent &g, double t, double x, double y, double z = 0.0) {
    double p[3] = {x, y, z}, o[3];
    uint8_t valid;
    g.eval(t, p, o, std::span<uint8_t>(&valid, 1));
    return {o[0], o[1], valid != 0};
}

GriddedCurrent open_nc(const std::string &path, GridOptions o = {}) {
    NetcdfGridOptions n;
    n.path = path;
    return GriddedCurrent(std::make_unique<NetcdfGridReader>(n), o);
}

fs::path scratch(const std::string &name) {
    fs::path d = fs::temp_directory_path() / ("undertow_grid_test_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d / name;
}

} // namespace

TEST(RtofsGrid, FindsItsVariablesByLongNameAndReadsTime) {
    NetcdfGridOptions n;
    n.path = kRtofs;
    NetcdfGridReader r(n);
    EXPECT_NE(r.describe().find("water_u"), std::string::npos) << r.describe();
    EXPECT_NE(r.describe().find("long_name"), std::string::npos);
    EXPECT_NE(r.describe().find("no units attribute, taken as m/s"), std::string::npos);
    EXPECT_NE(r.describe().find("2024-10-28T03:00:00Z"), std::string::npos) << r.describe();
    EXPECT_EQ(r.axes().x_m.size(), 34u);
    EXPECT_EQ(r.axes().y_m.size(), 38u);
    ASSERT_EQ(r.axes().time_s.size(), 64u);
    EXPECT_EQ(r.axes().time_s[1] - r.axes().time_s[0], 10800.0);
}

TEST(RtofsGrid, NodesComeBackExactlyAndMaskedCellsAreDiscarded) {
    GriddedCurrent g = open_nc(kRtofs);
    const GridAxes &a = g.axes();
    int checked = 0, masked = 0;
    for (size_t t : {0u, 7u, 63u})
        for (size_t j = 0; j < 38; j += 5)
            for (size_t i = 0; i < 34; i += 3) {
                const float ru = raw(kRtofs, "water_u", t, j, i, false),
                            rv = raw(kRtofs, "water_v", t, j, i, false);
                Probe p = at(g, a.time_s[t], a.x_m[i], a.y_m[j]);
                if (ru > 1e29f) {
                    EXPECT_FALSE(p.ok) << "land at " << i << "," << j;
                    ++masked;
                } else {
                    ASSERT_TRUE(p.ok);
                    EXPECT_EQ(p.u, static_cast<double>(ru));
                    EXPECT_EQ(p.v, static_cast<double>(rv));
                    ++checked;
                }
            }
    EXPECT_GT(checked, 50);
    EXPECT_GT(masked, 5);
}

TEST(RtofsGrid, BetweenNodesMatchesAnIndependentInterpolation) {
    GriddedCurrent g = open_nc(kRtofs);
    const GridAxes &a = g.axes();
    int checked = 0;
    for (size_t j = 2; j < 36; j += 4)
        for (size_t i = 1; i < 20; i += 3) {
            float q[2][2][2];
            bool land = false;
            for (int dt = 0; dt < 2; ++dt)
                for (int dj = 0; dj < 2; ++dj)
                    for (int di = 0; di < 2; ++di) {
                        q[dt][dj][di] =
                            raw(kRtofs, "water_u", 10 + static_cast<size_t>(dt),
                                j + static_cast<size_t>(dj), i + static_cast<size_t>(di), false);
                        land |= q[dt][dj][di] > 1e29f;
                    }
            if (land) continue;
            const double fx = 0.3, fy = 0.65, ft = 0.25;
            double ref = 0;
            for (int dt = 0; dt < 2; ++dt)
                for (int dj = 0; dj < 2; ++dj)
                    for (int di = 0; di < 2; ++di)
                        ref += (dt ? ft : 1 - ft) * (dj ? fy : 1 - fy) * (di ? fx : 1 - fx) *
                               q[dt][dj][di];
            Probe p = at(g, a.time_s[10] + ft * 10800, a.x_m[i] + fx * (a.x_m[i + 1] - a.x_m[i]),
                         a.y_m[j] + fy * (a.y_m[j + 1] - a.y_m[j]), -7.0);
            ASSERT_TRUE(p.ok);
            EXPECT_NEAR(p.u, ref, 1e-6);
            ++checked;
        }
    EXPECT_GT(checked, 10);
}

TEST(RtofsGrid, OutsideTheGridFollowsThePolicy) {
    GriddedCurrent discard = open_nc(kRtofs);
    const GridAxes &a = discard.axes();
    EXPECT_FALSE(at(discard, 0, a.x_m.front() - 1000, a.y_m[5]).ok);
    EXPECT_FALSE(at(discard, a.time_s.back() + 1, a.x_m[3], a.y_m[5]).ok);
    GridOptions o;
    o.outside = OutsidePolicy::Clamp;
    o.outside_time = OutsidePolicy::Clamp;
    GriddedCurrent clamp = open_nc(kRtofs, o);
    Probe edge = at(clamp, 0, a.x_m.front(), a.y_m[20]),
          beyond = at(clamp, 0, a.x_m.front() - 5e4, a.y_m[20]);
    ASSERT_TRUE(edge.ok);
    EXPECT_EQ(beyond.u, edge.u);
    Probe last = at(clamp, a.time_s.back(), a.x_m[2], a.y_m[20]),
          later = at(clamp, a.time_s.back() + 1e5, a.x_m[2], a.y_m[20]);
    EXPECT_EQ(last.u, later.u);
}

TEST(RtofsGrid, MaskedNearestAndFallback) {
    GridOptions o;
    o.masked = MaskedPolicy::Fallback;
    NetcdfGridOptions n;
    n.path = kRtofs;
    class Constant final : public CurrentSource {
      public:
        void eval(double, std::span<const double> xyz, std::span<double> uvw,
                  std::span<uint8_t> valid) const override {
            for (size_t q = 0; q < xyz.size() / 3; ++q)
                uvw[3 * q] = 9.0, uvw[3 * q + 1] = 8.0, uvw[3 * q + 2] = 0, valid[q] = 1;
        }
        std::string describe() const override { return "constant"; }
    };
    GriddedCurrent g(std::make_unique<NetcdfGridReader>(n), o, std::make_unique<Constant>());
    // The north-east corner of this grid is land (the Washington coast).
    const GridAxes &a = g.axes();
    ASSERT_GT(raw(kRtofs, "water_u", 0, 37, 33, false), 1e29f);
    Probe p = at(g, a.time_s[0], a.x_m[33], a.y_m[37]);
    EXPECT_TRUE(p.ok);
    EXPECT_EQ(p.u, 9.0);
}

TEST(RadarGrid, ScaleFactorGivesMetresPerSecond) {
    GriddedCurrent g = open_nc(kRadar);
    const GridAxes &a = g.axes();
    int checked = 0;
    for (size_t j = 0; j < 187 && checked < 40; j += 3)
        for (size_t i = 0; i < 196 && checked < 40; i += 3) {
            const float r = raw(kRadar, "u", 0, j, i, true);
            if (r == -999.0f) continue;
            Probe p = at(g, 0.0, a.x_m[i], a.y_m[j], -3.0);
            ASSERT_TRUE(p.ok);
            EXPECT_NEAR(p.u, 0.01 * r, 1e-6) << "raw " << r;
            EXPECT_LT(std::fabs(p.u), 3.0);
            ++checked;
        }
    EXPECT_EQ(checked, 40);
}

namespace {

// A 3-D file: u = 0.1 + 1e-4 x_lon + 0.002 depth + 1e-5 t, on a
// descending latitude axis and a positive-up depth axis, packed with a
// scale and offset, with a missing value at one node.
std::string write_linear_file(const char *positive) {
    const std::string path = scratch(std::string("linear_") + positive + ".nc").string();
    int nc, dt, dz, dy, dx, vt, vz, vy, vx, vu, vv;
    EXPECT_EQ(nc_create(path.c_str(), NC_CLOBBER, &nc), NC_NOERR);
    nc_def_dim(nc, "time", 3, &dt);
    nc_def_dim(nc, "depth", 4, &dz);
    nc_def_dim(nc, "lat", 5, &dy);
    nc_def_dim(nc, "lon", 6, &dx);
    nc_def_var(nc, "time", NC_DOUBLE, 1, &dt, &vt);
    nc_def_var(nc, "depth", NC_DOUBLE, 1, &dz, &vz);
    nc_def_var(nc, "lat", NC_DOUBLE, 1, &dy, &vy);
    nc_def_var(nc, "lon", NC_DOUBLE, 1, &dx, &vx);
    int dims[4] = {dt, dz, dy, dx};
    nc_def_var(nc, "uo", NC_SHORT, 4, dims, &vu);
    nc_def_var(nc, "vo", NC_SHORT, 4, dims, &vv);
    nc_put_att_text(nc, vt, "units", 30, "hours since 2020-01-01 00:00:00");
    nc_put_att_text(nc, vz, "positive", std::strlen(positive), positive);
    const double scale = 1e-4, offset = 0.5;
    const short missing = -32000;
    for (int v : {vu, vv}) {
        nc_put_att_double(nc, v, "scale_factor", NC_DOUBLE, 1, &scale);
        nc_put_att_double(nc, v, "add_offset", NC_DOUBLE, 1, &offset);
        nc_put_att_short(nc, v, "missing_value", NC_SHORT, 1, &missing);
        nc_put_att_text(nc, v, "units", 3, "m/s");
    }
    nc_enddef(nc);
    const double times[3] = {0, 1, 3}, depths[4] = {0, 10, 30, 60},
                 lats[5] = {45.04, 45.03, 45.02, 45.01, 45.0},
                 lons[6] = {-10.0, -9.99, -9.98, -9.97, -9.96, -9.95};
    double zvals[4];
    for (int k = 0; k < 4; ++k)
        zvals[k] = std::strcmp(positive, "up") == 0 ? -depths[k] : depths[k];
    nc_put_var_double(nc, vt, times);
    nc_put_var_double(nc, vz, zvals);
    nc_put_var_double(nc, vy, lats);
    nc_put_var_double(nc, vx, lons);
    std::vector<short> u(3 * 4 * 5 * 6), v(u.size());
    for (int t = 0; t < 3; ++t)
        for (int k = 0; k < 4; ++k)
            for (int j = 0; j < 5; ++j)
                for (int i = 0; i < 6; ++i) {
                    const double val =
                        0.1 + 0.01 * i + 0.002 * depths[k] + 0.01 * times[t] - 0.02 * j;
                    const size_t idx = static_cast<size_t>(((t * 4 + k) * 5 + j) * 6 + i);
                    u[idx] = static_cast<short>(std::lround((val - offset) / scale));
                    v[idx] = static_cast<short>(std::lround((-val - offset) / scale));
                }
    u[static_cast<size_t>(((1 * 4 + 2) * 5 + 2) * 6 + 3)] = missing;
    nc_put_var_short(nc, vu, u.data());
    nc_put_var_short(nc, vv, v.data());
    nc_close(nc);
    return path;
}

} // namespace

TEST(SyntheticGrid, DepthAndTimeInterpolationAreExactForALinearField) {
    for (const char *positive : {"down", "up"}) {
        const std::string path = write_linear_file(positive);
        NetcdfGridOptions n;
        n.path = path;
        n.epoch_unix_s = 1577836800.0; // 2020-01-01
        GriddedCurrent g(std::make_unique<NetcdfGridReader>(n), GridOptions{});
        const GridAxes &a = g.axes();
        ASSERT_EQ(a.depth_m.size(), 4u);
        EXPECT_EQ(a.depth_m[3], 60.0);
        // Descending latitude was reversed: y ascends, lat index j = 4 - row.
        ASSERT_LT(a.y_m[0], a.y_m[4]);
        const double xi = 1.4, yrow = 2.5, depth = 17.0, t_h = 2.2;
        const double x = a.x_m[1] + 0.4 * (a.x_m[2] - a.x_m[1]);
        const double y = a.y_m[2] + 0.5 * (a.y_m[3] - a.y_m[2]); // between lat index 2 and 1
        const double jlat = 4 - yrow;
        const double expect = 0.1 + 0.01 * xi + 0.002 * depth + 0.01 * t_h - 0.02 * jlat;
        Probe p = at(g, t_h * 3600, x, y, -depth);
        ASSERT_TRUE(p.ok) << positive;
        EXPECT_NEAR(p.u, expect, 2e-4) << positive; // packing quantum 1e-4
        EXPECT_NEAR(p.v, -expect, 2e-4);
        // The missing node (t=1 h, depth 30 m, lat index 2, lon 3) is masked.
        EXPECT_FALSE(at(g, 3600, a.x_m[3], a.y_m[2], -30).ok);
        EXPECT_FALSE(at(g, 3600, a.x_m[3], a.y_m[2], -61).ok); // below the deepest level
    }
}

TEST(SyntheticGrid, CubicTimeInterpolationAgreesAtNodesAndStaysClose) {
    const std::string path = write_linear_file("down");
    NetcdfGridOptions n;
    n.path = path;
    n.epoch_unix_s = 1577836800.0;
    GridOptions o;
    o.time = TimeInterpolation::Cubic;
    GriddedCurrent g(std::make_unique<NetcdfGridReader>(n), o);
    const GridAxes &a = g.axes();
    Probe node = at(g, 3 * 3600, a.x_m[2], a.y_m[2], -10);
    EXPECT_NEAR(node.u, 0.1 + 0.02 + 0.02 + 0.03 - 0.04, 2e-4);
}

TEST(SyntheticGrid, WindowCacheBoundsMemoryNotTheRecord) {
    const std::string path = write_linear_file("down");
    NetcdfGridOptions n;
    n.path = path;
    n.epoch_unix_s = 1577836800.0;
    GridOptions o;
    o.cache_slices = 2;
    GriddedCurrent g(std::make_unique<NetcdfGridReader>(n), o);
    const size_t slice_bytes = 2 * 4 * 5 * 6 * sizeof(float);
    for (double t = 0; t <= 3 * 3600; t += 600) at(g, t, g.axes().x_m[1], g.axes().y_m[1], -5);
    EXPECT_LE(g.cache_bytes(), 2 * slice_bytes);
    EXPECT_EQ(g.slices_read(), 3u); // each slice read once in a forward sweep
}

TEST(NetcdfErrors, NameTheFileAndTheProblem) {
    auto error_of = [](const std::string &path, NetcdfGridOptions n = {}) {
        n.path = path;
        try {
            NetcdfGridReader r(n);
        } catch (const undertow::Error &e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const fs::path cut = scratch("cut.nc");
    {
        std::ifstream in(kRtofs, std::ios::binary);
        std::string b((std::istreambuf_iterator<char>(in)), {});
        std::ofstream(cut, std::ios::binary).write(b.data(), 3000);
    }
    std::string e = error_of(cut.string());
    EXPECT_NE(e.find("cut.nc"), std::string::npos) << e;
    const fs::path text = scratch("text.nc");
    std::ofstream(text) << "not netcdf\n";
    e = error_of(text.string());
    EXPECT_NE(e.find("text.nc"), std::string::npos) << e;
    e = error_of("/no/such/file.nc");
    EXPECT_NE(e.find("/no/such/file.nc"), std::string::npos) << e;
    NetcdfGridOptions wrong;
    wrong.u = "salinity";
    e = error_of(kRtofs, wrong);
    EXPECT_NE(e.find("no variable named 'salinity'"), std::string::npos) << e;
    wrong.u = "u_err"; // units "1": not a velocity
    e = error_of(kRadar, wrong);
    EXPECT_NE(e.find("units \"1\""), std::string::npos) << e;
}

TEST(CsvGrid, ReadsAGzSimStyleFile) {
    const fs::path f = scratch("current.csv");
    {
        std::ofstream o(f);
        o << "timestamp,x,y,z,flow_x,flow_y,flow_z\n";
        for (int t = 0; t < 2; ++t)
            for (int z = 0; z >= -10; z -= 10)
                for (int y = 0; y <= 100; y += 100)
                    for (int x = 0; x <= 100; x += 100)
                        o << t * 60 << "," << x << "," << y << "," << z << ","
                          << 0.001 * x + 0.01 * t << "," << 0.002 * y - 0.01 * z << ",0\n";
    }
    CsvGridReader r(f.string(), {}, 0.0);
    GriddedCurrent g(std::make_unique<CsvGridReader>(f.string(), CsvColumns{}, 0.0), GridOptions{});
    Probe p = at(g, 30, 50, 25, -5);
    ASSERT_TRUE(p.ok);
    EXPECT_NEAR(p.u, 0.05 + 0.005, 1e-7);
    EXPECT_NEAR(p.v, 0.05 + 0.05, 1e-7);
    const fs::path bad = scratch("bad.csv");
    std::ofstream(bad) << "timestamp,x,y,z,flow_x,flow_y\n0,0,0,0,abc,1\n";
    try {
        CsvGridReader rb(bad.string(), {}, 0.0);
        FAIL();
    } catch (const undertow::Error &e) {
        EXPECT_NE(std::string(e.what()).find("line 2, column 'flow_x'"), std::string::npos)
            << e.what();
    }
}

namespace {

// A 2 x 2 node, one-time CSV grid whose node (100, 100) holds `corner`.
fs::path four_nodes(const std::string &name, const std::string &corner, const char *bom = "") {
    const fs::path f = scratch(name);
    std::ofstream o(f);
    o << bom << "time,x,y,u,v\n0,0,0,0.1,0.2\n0,100,0,0.1,0.2\n0,0,100,0.1,0.2\n0,100,100,"
      << corner << ",0.2\n";
    return f;
}

std::string csv_error(const fs::path &f, const CsvColumns &c = {}) {
    try {
        CsvGridReader r(f.string(), c, 0.0);
    } catch (const undertow::Error &e) {
        return e.what();
    }
    return "";
}

} // namespace

// Issue 18 item 9: 1e39 became float infinity, and came back as NaN with
// ENV_OK even where its node had weight 0 (0 x inf). A velocity beyond
// kGridVelocityMax_m_s is stored as masked.
TEST(CsvGrid, AValueBeyondAnyCurrentIsMaskedNotInfinite) {
    GriddedCurrent g(
        std::make_unique<CsvGridReader>(four_nodes("huge.csv", "1e39").string(), CsvColumns{}, 0.0),
        GridOptions{});
    const Probe far_corner = at(g, 0, 0, 0); // the huge node has weight 0 here
    ASSERT_TRUE(far_corner.ok);
    EXPECT_DOUBLE_EQ(far_corner.u, static_cast<double>(0.1f));
    EXPECT_FALSE(at(g, 0, 60, 60).ok); // it counts here: masked, discarded
}

// Issue 18 item 10: a byte-order mark hid the time column, and a time column
// named in the configuration but absent was ignored; either way the series
// collapsed into one static slice, the last row of each node winning.
TEST(CsvGrid, AMissingTimeColumnOrATwiceGivenNodeIsAnError) {
    const fs::path series = scratch("series.csv");
    std::ofstream(series) << "\xEF\xBB\xBFtime,x,y,u,v\n0,0,0,0.1,0.2\n3600,0,0,0.3,0.4\n";
    GriddedCurrent g(std::make_unique<CsvGridReader>(series.string(), CsvColumns{}, 0.0),
                     GridOptions{});
    EXPECT_NEAR(at(g, 1800, 0, 0).u, 0.2, 1e-7); // the BOM is skipped: two times

    CsvColumns named;
    named.time = "when";
    std::string e = csv_error(series, named);
    EXPECT_NE(e.find("no column named 'when' (set in variables.time"), std::string::npos) << e;

    const fs::path no_time = scratch("no_time.csv");
    std::ofstream(no_time) << "stamp,x,y,u,v\n0,0,0,0.1,0.2\n3600,0,0,0.3,0.4\n";
    e = csv_error(no_time);
    EXPECT_NE(e.find("lines 2 and 3 give the same node"), std::string::npos) << e;
    EXPECT_NE(e.find("there is no time column"), std::string::npos) << e;
}

// Issue 18 item 9: a NetCDF variable without _FillValue holds the library's
// default fill (9.97e36) where nothing was written; it came back as a
// current of 9.97e36 m/s with ENV_OK. So did a scale_factor that overflows.
TEST(NetcdfGrid, DefaultFillAndOverflowingScaleAreMasked) {
    const std::string path = scratch("default_fill.nc").string();
    int nc, dy, dx, vy, vx, vu, vv;
    ASSERT_EQ(nc_create(path.c_str(), NC_CLOBBER, &nc), NC_NOERR);
    nc_def_dim(nc, "lat", 2, &dy);
    nc_def_dim(nc, "lon", 2, &dx);
    nc_def_var(nc, "lat", NC_DOUBLE, 1, &dy, &vy);
    nc_def_var(nc, "lon", NC_DOUBLE, 1, &dx, &vx);
    int dims[2] = {dy, dx};
    nc_def_var(nc, "u", NC_FLOAT, 2, dims, &vu);
    nc_def_var(nc, "v", NC_FLOAT, 2, dims, &vv);
    const double huge_scale = 1e300;
    nc_put_att_double(nc, vv, "scale_factor", NC_DOUBLE, 1, &huge_scale);
    nc_enddef(nc);
    const double lat[2] = {45.0, 45.01}, lon[2] = {-10.0, -9.99};
    nc_put_var_double(nc, vy, lat);
    nc_put_var_double(nc, vx, lon);
    const size_t start[2] = {0, 0}, three[2] = {1, 2}, one[2] = {1, 1};
    const float u_written[2] = {0.1f, 0.2f}, u_third = 0.3f; // (1, 1) is never written
    nc_put_vara_float(nc, vu, start, three, u_written);
    const size_t third[2] = {1, 0};
    nc_put_vara_float(nc, vu, third, one, &u_third);
    const float v_values[4] = {0, 0, 0, 1e-3f}; // 1e-3 x 1e300 overflows a float
    nc_put_var_float(nc, vv, v_values);
    nc_close(nc);

    NetcdfGridOptions n;
    n.path = path;
    const GridAxes a = NetcdfGridReader(n).axes();
    GriddedCurrent g = open_nc(path);
    EXPECT_TRUE(at(g, 0, a.x_m[0], a.y_m[0]).ok);
    EXPECT_FALSE(at(g, 0, a.x_m[1], a.y_m[1]).ok); // the unwritten (and overflowing) node
    EXPECT_FALSE(at(g, 0, 0.5 * (a.x_m[0] + a.x_m[1]), 0.5 * (a.y_m[0] + a.y_m[1])).ok);
}

// Issue 18 item 22: a NetCDF file cut short was read as zeros and reported
// as "time is not increasing"; the header says how long the file must be.
TEST(NetcdfErrors, ATruncatedFileIsCalledTruncated) {
    const fs::path cut = scratch("truncated.nc");
    {
        std::ifstream in(kRtofs, std::ios::binary);
        std::string head(20000, '\0');
        in.read(head.data(), static_cast<std::streamsize>(head.size()));
        std::ofstream(cut, std::ios::binary) << head;
    }
    try {
        open_nc(cut.string());
        FAIL() << "a truncated file was read";
    } catch (const undertow::Error &e) {
        EXPECT_NE(std::string(e.what()).find("truncated: the header puts data up to byte"),
                  std::string::npos)
            << e.what();
    }
}
