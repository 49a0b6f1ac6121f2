// The BEM database readers against the files' own documentation
// (../shared/bem/FORMATS.md) and against reference.json, which shares the
// NetCDF's solution: values at the nodes, conventions, interpolation between
// the nodes against the whole-mesh Froude-Krylov integral, and bad files.
#include <cmath>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <csignal>
#include <functional>
#include <netcdf.h>
#include <numbers>
#include <unistd.h>

#include "mesh/builtin_meshes.hpp"
#include "undertow/sdk/error.hpp"
#include "undertow/waves/database_model.hpp"
#include "undertow/waves/vehicle_body.hpp"

using namespace undertow::waves;
namespace fs = std::filesystem;

namespace {

const std::string kBem = UNDERTOW_SHARED_BEM;
const std::string kNc = kBem + "/remus_d2_capytaine.nc";
constexpr double kDeg = std::numbers::pi / 180;

nlohmann::json remus_reference() {
    std::ifstream in(kBem + "/reference.json");
    EXPECT_TRUE(in.good()) << kBem << "/reference.json";
    return nlohmann::json::parse(in)["cases"]["remus_d2"];
}

cplx z(const nlohmann::json &v) { return {v[0].get<double>(), v[1].get<double>()}; }

size_t node(const std::vector<double> &grid, double x) {
    for (size_t i = 0; i < grid.size(); ++i)
        if (std::fabs(grid[i] - x) < 1e-9) return i;
    ADD_FAILURE() << "no node at " << x;
    return 0;
}

WamitSettings remus_wamit(bool motion_first) {
    WamitSettings s;
    s.motion_first = motion_first;
    return s;
}

// A scratch copy of the WAMIT files to spoil one of.
struct WamitCopy {
    WamitCopy() {
        dir = fs::temp_directory_path() /
              ("undertow_wamit_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        fs::create_directories(dir);
        for (const char *e : {".1", ".3", ".3fk", ".3sc", ".hst"})
            fs::copy_file(kBem + "/remus_d2_wamit" + e, dir / (std::string("r") + e));
    }
    ~WamitCopy() { fs::remove_all(dir); }
    std::string stem() const { return (dir / "r").string(); }
    std::string read(const char *ext) const {
        std::ifstream in(stem() + ext);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }
    void write(const char *ext, const std::string &text) const {
        std::ofstream(stem() + ext) << text;
    }
    // Field `field` (from 0) of line `line` (from 0) replaced by `value`.
    void set_field(const char *ext, size_t line, size_t field, const std::string &value) const {
        std::istringstream in(read(ext));
        std::string l, out;
        for (size_t n = 0; std::getline(in, l); ++n) {
            if (n == line) {
                std::istringstream f(l);
                std::string x, joined;
                for (size_t k = 0; f >> x; ++k)
                    joined += (k ? "\t" : "") + (k == field ? value : x);
                l = joined;
            }
            out += l + "\n";
        }
        write(ext, out);
    }
    fs::path dir;
    static inline int counter = 0;
};

std::string error_of(const std::function<void()> &f) {
    try {
        f();
    } catch (const undertow::Error &e) {
        EXPECT_EQ(e.status(), ENV_ERROR);
        return e.what();
    }
    ADD_FAILURE() << "no error";
    return "";
}

} // namespace

TEST(HydroDatabase, CapytaineIsReadInTheProjectsConventions) {
    const HydroDatabase db = read_capytaine(kNc);
    ASSERT_EQ(db.omega.size(), 6u);
    ASSERT_EQ(db.heading.size(), 5u);
    EXPECT_DOUBLE_EQ(db.submergence, 2.0);
    EXPECT_TRUE(std::isinf(db.water.depth));
    EXPECT_EQ(db.water.density, 1025.0);
    EXPECT_TRUE(db.split);
    // FORMATS.md's samples, conjugated to e^{+iωt}.
    const size_t w2 = node(db.omega, 2.0), b0 = node(db.heading, 0.0),
                 b90 = node(db.heading, std::numbers::pi / 2);
    EXPECT_NEAR(db.added_mass[w2](2, 2), 30.7845, 1e-4);
    EXPECT_NEAR(db.damping[w2](2, 2), 0.051970, 1e-6);
    const cplx heave = db.excitation[w2 * 5 + b90][2], pitch = db.excitation[w2 * 5 + b0][4];
    EXPECT_NEAR(heave.real(), -111.631, 1e-3);
    EXPECT_NEAR(heave.imag(), 0.04601, 1e-5);
    EXPECT_NEAR(pitch.real(), -0.43703, 1e-5);
    EXPECT_NEAR(pitch.imag(), -4.57092, 1e-5);
    // The added mass and damping are those reference.json keeps for this
    // mesh (levels["40"]), bit for bit; the diffraction to 1e-4 of its
    // group's largest (another tabulation of the Green function).
    const auto ref = remus_reference();
    for (const auto &r : ref["radiation"]) {
        const size_t w = node(db.omega, r["omega"].get<double>());
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
                EXPECT_EQ(db.added_mass[w](i, j),
                          r["levels"]["40"]["added_mass"][i][j].get<double>());
                EXPECT_EQ(db.damping[w](i, j), r["levels"]["40"]["damping"][i][j].get<double>());
            }
    }
    double largest[2] = {0, 0};
    for (const auto &p : ref["points"])
        for (int j = 0; j < 6; ++j)
            largest[j / 3] =
                std::max(largest[j / 3], std::abs(z(p["levels"]["40"]["diffraction"][j])));
    for (const auto &p : ref["points"]) {
        const size_t n = node(db.omega, p["omega"].get<double>()) * 5 +
                         node(db.heading, p["heading_deg"].get<double>() * kDeg);
        for (int j = 0; j < 6; ++j)
            EXPECT_LE(std::abs(db.diffraction[n][j] - z(p["levels"]["40"]["diffraction"][j])),
                      1e-4 * largest[j / 3])
                << "mode " << j << " at " << p["omega"] << " rad/s, " << p["heading_deg"] << " deg";
    }
}

TEST(HydroDatabase, WamitFilesGiveTheNetcdfsValues) {
    const HydroDatabase nc = read_capytaine(kNc);
    // Capytaine's exporter writes the .1 rows motion mode first.
    const HydroDatabase w = read_wamit(kBem + "/remus_d2_wamit.1", remus_wamit(true));
    ASSERT_EQ(w.omega.size(), nc.omega.size());
    ASSERT_EQ(w.heading.size(), nc.heading.size());
    EXPECT_TRUE(w.split);
    for (size_t i = 0; i < w.omega.size(); ++i) {
        EXPECT_NEAR(w.omega[i], nc.omega[i], 1e-6 * nc.omega[i]);
        const double amax = nc.added_mass[i].cwiseAbs().maxCoeff();
        const double bmax = nc.damping[i].cwiseAbs().maxCoeff();
        for (int r = 0; r < 6; ++r)
            for (int c = 0; c < 6; ++c) {
                EXPECT_LE(std::fabs(w.added_mass[i](r, c) - nc.added_mass[i](r, c)),
                          1e-6 * std::fabs(nc.added_mass[i](r, c)) + 1e-12 * amax);
                EXPECT_LE(std::fabs(w.damping[i](r, c) - nc.damping[i](r, c)),
                          1e-6 * std::fabs(nc.damping[i](r, c)) + 1e-12 * bmax);
            }
    }
    for (size_t h = 0; h < w.heading.size(); ++h) EXPECT_NEAR(w.heading[h], nc.heading[h], 1e-12);
    for (size_t n = 0; n < w.excitation.size(); ++n)
        for (int j = 0; j < 6; ++j) {
            const double tol = 1e-6 * std::abs(nc.excitation[n][j]) + 1e-9;
            EXPECT_LE(std::abs(w.excitation[n][j] - nc.excitation[n][j]), tol);
            EXPECT_LE(std::abs(w.froude_krylov[n][j] - nc.froude_krylov[n][j]),
                      1e-6 * std::abs(nc.froude_krylov[n][j]) + 1e-9);
        }
    EXPECT_NEAR(w.hydrostatics(3, 5), -0.0269, 1e-4);
    // Read by the manual (force mode first), the couplings are the
    // transpose: A35 is the NetCDF's A53.
    const HydroDatabase manual = read_wamit(kBem + "/remus_d2_wamit", remus_wamit(false));
    const size_t w2 = node(nc.omega, 2.0);
    EXPECT_NEAR(manual.added_mass[w2](2, 4), nc.added_mass[w2](4, 2), 1e-6 * 0.27);
    EXPECT_GT(std::fabs(manual.added_mass[w2](2, 4) - nc.added_mass[w2](2, 4)), 1e-3 * 0.27);
}

TEST(HydroDatabase, TheModelAgreesWithTheReferenceWithinWhatItsMeshExplains) {
    // FORMATS.md: this 40-around mesh against the extrapolated reference,
    // excitation 0.996-1.038, A22/A33 +2.9 %, B22/B33 +3.8 %.
    const DatabaseModel m(read_capytaine(kNc));
    const auto ref = remus_reference();
    double largest[2] = {0, 0};
    for (const auto &p : ref["points"])
        for (int j = 0; j < 6; ++j)
            largest[j / 3] = std::max(largest[j / 3], std::abs(z(p["total"][j])));
    for (const auto &p : ref["points"]) {
        const double w = p["omega"].get<double>(), beta = p["heading_deg"].get<double>();
        const TransferTerms t = m.transfer({w, beta * kDeg, 0.0, 2.0});
        for (int j = 0; j < 6; ++j) {
            const cplx r = z(p["total"][j]);
            if (std::abs(r) < 0.01 * largest[j / 3]) continue;
            EXPECT_NEAR(std::abs(t.total[j]) / std::abs(r), 1.0, 0.045)
                << "mode " << j << " at " << w << " rad/s, " << beta << " deg";
            EXPECT_LT(std::abs(std::arg(t.total[j] / r)), 1.0 * kDeg);
        }
    }
    for (const auto &r : ref["radiation"]) {
        const Radiation ours = m.radiation({r["omega"].get<double>(), 0.0, 0.0, 2.0});
        for (int i : {1, 2}) {
            EXPECT_NEAR(ours.added_mass(i, i) / r["added_mass"][i][i].get<double>(), 1.029, 0.005);
            EXPECT_NEAR(ours.damping(i, i) / r["damping"][i][i].get<double>(), 1.038, 0.01);
        }
    }
}

TEST(HydroDatabase, CumminsKernelGivesBackTheDamping) {
    // B(ω) = ∫ K(t) cos ωt dt: the kernel's cosine transform returns the
    // table between its nodes.
    const DatabaseModel m(read_capytaine(kNc));
    const double dt = 0.01;
    const size_t n = 6000;
    const auto k = m.impulse_response(2.0, dt, n);
    for (int i : {1, 2, 4}) {
        double largest = 0;
        for (const Matrix6d &b : m.database().damping) largest = std::max(largest, b(i, i));
        for (double w : {1.0, 1.5, 2.0, 3.0}) {
            double b = 0;
            for (size_t s = 0; s < n; ++s)
                b += (s == 0 ? 0.5 : 1.0) * k[s](i, i) * std::cos(w * dt * static_cast<double>(s)) *
                     dt;
            const double expect = m.radiation({w, 0.0, 0.0, 2.0}).damping(i, i);
            EXPECT_NEAR(b, expect, 0.02 * largest) << "mode " << i << " at " << w << " rad/s";
        }
    }
    EXPECT_EQ(m.added_mass_infinite(1.0), m.database().added_mass.back());
}

TEST(HydroDatabase, BadFilesGiveErrorsNamingTheFileAndWhat) {
    {
        WamitCopy c;
        c.set_field(".1", 14, 1, "7");
        const std::string e = error_of([&] { read_wamit(c.stem(), {}); });
        EXPECT_NE(e.find("r.1: line"), std::string::npos) << e;
        EXPECT_NE(e.find("6x6"), std::string::npos) << e;
    }
    {
        WamitCopy c;
        c.set_field(".3", 90, 5, "nan");
        EXPECT_NE(error_of([&] { read_wamit(c.stem(), {}); }).find("r.3: line"), std::string::npos);
    }
    {
        WamitCopy c; // the rows of the first period of .3 left out
        std::string t = c.read(".3");
        const std::string first = t.substr(0, t.find_first_of(" \t"));
        std::istringstream in(t);
        std::string line, kept;
        while (std::getline(in, line))
            if (line.rfind(first, 0) != 0) kept += line + "\n";
        c.write(".3", kept);
        const std::string e = error_of([&] { read_wamit(c.stem(), {}); });
        EXPECT_NE(e.find("missing frequency"), std::string::npos) << e;
    }
    {
        WamitCopy c; // half of .1: pairs missing at some periods only
        const std::string t = c.read(".1");
        c.write(".1", t.substr(0, t.find('\n', t.size() / 2) + 1));
        const std::string e = error_of([&] { read_wamit(c.stem(), {}); });
        EXPECT_NE(e.find("truncated"), std::string::npos) << e;
    }
    {
        WamitCopy c; // a Froude-Krylov part from another solution
        c.set_field(".3fk", 2, 5, "1.0");
        const std::string e = error_of([&] { read_wamit(c.stem(), {}); });
        EXPECT_NE(e.find("not Froude-Krylov plus diffraction"), std::string::npos) << e;
    }
    const fs::path dir = fs::temp_directory_path() / ("undertow_nc_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    {
        std::ifstream in(kNc, std::ios::binary);
        std::string bytes((std::istreambuf_iterator<char>(in)), {});
        const std::string cut = (dir / "cut.nc").string();
        std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
        const std::string e = error_of([&] { read_capytaine(cut); });
        EXPECT_NE(e.find("cut.nc"), std::string::npos) << e;
    }
    // Through the CDL text: a convention that cannot be told, a NaN, a
    // matrix that is not 6x6.
    const std::string cdl = (dir / "r.cdl").string();
    ASSERT_EQ(std::system(("ncdump " + kNc + " > " + cdl).c_str()), 0);
    auto spoiled = [&](const std::string &sed, const std::string &name) {
        const std::string out = (dir / name).string();
        const std::string cmd = "sed -e '" + sed + "' " + cdl + " > " + cdl +
                                ".x && ncgen -k nc4 -o " + out + " " + cdl + ".x";
        EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
        return out;
    };
    std::string e = error_of([&] { read_capytaine(spoiled("/wave_direction:units/d", "u.nc")); });
    EXPECT_NE(e.find("wave_direction"), std::string::npos) << e;
    EXPECT_NE(e.find("cannot be told"), std::string::npos) << e;
    e = error_of(
        [&] { read_capytaine(spoiled("/^ added_mass =/{n;s/1.57178820082319/NaN/}", "n.nc")); });
    EXPECT_NE(e.find("added_mass"), std::string::npos) << e;
    EXPECT_NE(e.find("NaN"), std::string::npos) << e;
    e = error_of([&] { read_capytaine(spoiled("s/\"Yaw\"/\"Flex\"/g", "d.nc")); });
    EXPECT_NE(e.find("dof named yaw"), std::string::npos) << e;
    {
        // A file that claims more values than any database holds (a damaged
        // dataspace does this: HDF5 would serve fill values for all of
        // them): refused before anything is allocated or read.
        const std::string big = (dir / "big.nc").string();
        int id = 0, d[3] = {}, v = 0;
        ASSERT_EQ(nc_create(big.c_str(), NC_NETCDF4 | NC_CLOBBER, &id), NC_NOERR);
        nc_def_dim(id, "omega", 5000000, &d[0]);
        nc_def_dim(id, "radiating_dof", 6, &d[1]);
        nc_def_dim(id, "influenced_dof", 6, &d[2]);
        nc_def_var(id, "omega", NC_DOUBLE, 1, &d[0], &v);
        nc_def_var(id, "added_mass", NC_DOUBLE, 3, d, &v);
        const size_t chunk[3] = {1000, 6, 6};
        nc_def_var_chunking(id, v, NC_CHUNKED, chunk);
        nc_def_var_chunking(id, v - 1, NC_CHUNKED, chunk);
        for (const char *name : {"rho", "g", "water_depth", "forward_speed"}) {
            int s = 0;
            nc_def_var(id, name, NC_DOUBLE, 0, nullptr, &s);
            const double value = std::string(name) == "forward_speed" ? 0.0 : 1000.0;
            nc_put_var_double(id, s, &value);
        }
        ASSERT_EQ(nc_close(id), NC_NOERR);
        EXPECT_LT(fs::file_size(big), 100000u);
        e = error_of([&] { read_capytaine(big); });
        EXPECT_NE(e.find("too large for a hydrodynamic database"), std::string::npos) << e;
    }
    fs::remove_all(dir);
}

// Issue 25, item 8: a database with an impossible geometry or unit gave
// loads up to 1e195 with status OK. The strips model's ranges, and the span
// of the headings (radians written where degrees belong all lie within 3.2).
TEST(HydroDatabase, AnImpossibleGeometryOrUnitIsRefusedWithTheNumbers) {
    const HydroDatabase good = read_capytaine(kNc);
    EXPECT_NO_THROW(check_database(good));
    const struct {
        std::function<void(HydroDatabase &)> spoil;
        const char *words;
    } cases[] = {
        {[](HydroDatabase &d) { d.water.depth = 1e-9; }, "water depth 0.000000 m is outside"},
        {[](HydroDatabase &d) { d.submergence = 1e9; }, "1e-3 to 1e5 m down"},
        {[](HydroDatabase &d) { d.water.depth = 1.5; }, "at or below the sea floor (1.500000 m)"},
        {[](HydroDatabase &d) { d.water.density = 1e-3; }, "water density"},
        {[](HydroDatabase &d) {
             for (size_t i = 0; i < d.heading.size(); ++i)
                 d.heading[i] = static_cast<double>(i) * 0.7854 * std::numbers::pi / 180;
         },
         "were radians written where the file's unit is degrees?"},
        {[](HydroDatabase &d) {
             for (double &w : d.omega) w *= 1e4;
         },
         "a table in periods, or in Hz?"},
    };
    for (const auto &c : cases) {
        HydroDatabase d = good;
        c.spoil(d);
        try {
            check_database(d);
            ADD_FAILURE() << "accepted: " << c.words;
        } catch (const undertow::Error &e) {
            EXPECT_NE(std::string(e.what()).find(c.words), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(good.source), std::string::npos) << e.what();
        }
    }
}

TEST(HydroDatabase, ShortWavesDeepDownGiveZeroNotNaN) {
    // e^{kd} at 60 rad/s and 2 m is e^{734}: past a double. The loads there
    // are nil, and must come out as numbers.
    const DatabaseModel m(read_capytaine(kNc));
    for (double w : {20.0, 60.0, 300.0}) {
        const TransferTerms t = m.transfer({w, 0.3, 0.0, 2.0});
        const TransferTerms up = m.transfer({w, 0.3, 0.0, 0.5});
        const Radiation r = m.radiation({w, 0.3, 0.0, 2.0});
        for (int j = 0; j < 6; ++j) {
            EXPECT_TRUE(std::isfinite(std::abs(t.total[j]))) << w;
            EXPECT_TRUE(std::isfinite(std::abs(up.total[j]))) << w;
        }
        EXPECT_TRUE(r.added_mass.allFinite() && r.damping.allFinite()) << w;
    }
}

TEST(HydroDatabase, TheModelReproducesTheNodesAndInterpolatesLikeTheMesh) {
    const DatabaseModel m(read_capytaine(kNc));
    const HydroDatabase &db = m.database();
    EXPECT_TRUE(m.covers_every_heading()); // 0-180 and the mirror
    for (size_t wi = 0; wi < db.omega.size(); ++wi) {
        for (size_t h = 0; h < db.heading.size(); ++h) {
            const TransferTerms t = m.transfer({db.omega[wi], db.heading[h], 0.0, 2.0});
            for (int j = 0; j < 6; ++j) {
                const cplx x = db.excitation[wi * 5 + h][j];
                EXPECT_LE(std::abs(t.total[j] - x), 1e-12 * std::abs(x) + 1e-300);
                EXPECT_LE(std::abs(t.diffraction[j] - db.diffraction[wi * 5 + h][j]),
                          1e-12 * std::abs(db.diffraction[wi * 5 + h][j]) + 1e-300);
            }
        }
        const Radiation r = m.radiation({db.omega[wi], 0.0, 0.0, 2.0});
        EXPECT_LE((r.added_mass - db.added_mass[wi]).cwiseAbs().maxCoeff(), 1e-12 * 30);
        EXPECT_LE((r.damping - db.damping[wi]).cwiseAbs().maxCoeff(),
                  1e-12 * db.damping[wi].cwiseAbs().maxCoeff() + 1e-300);
    }
    // Between the nodes, against the incident pressure integrated over the
    // REMUS hull's own mesh (independent of the BEM's table): at the nodes
    // they agree within 0.5 % (FORMATS.md), between them within 2 %.
    StripOptions o;
    o.corrections_3d = false;
    const VehicleBody v = build_vehicle(builtin_mesh("remus100_hull"), "builtin:remus100_hull", 40,
                                        FinOptions{}, db.water, o);
    for (double w : {1.5, 2.5, 3.5})
        for (double beta : {22.5, 67.5, 112.5, 247.5})
            for (int j : {0, 1, 2}) {
                const WaveCondition c{w, beta * kDeg, 0.0, 2.0};
                const cplx mesh = v.model->transfer(c).froude_krylov_3d[j];
                const cplx ours = m.transfer(c).froude_krylov[j];
                if (std::abs(mesh) < 0.05 * 100) continue; // under 5 % of the largest force
                EXPECT_NEAR(std::abs(ours) / std::abs(mesh), 1.0, 0.02)
                    << "mode " << j << " at " << w << " rad/s, " << beta << " deg";
                EXPECT_LT(std::abs(std::arg(ours / mesh)), 2 * kDeg);
            }
    // The mirror: waves towards the right are those towards the left seen
    // in a mirror.
    const TransferTerms left = m.transfer({2.0, 90 * kDeg, 0.0, 2.0});
    const TransferTerms right = m.transfer({2.0, 270 * kDeg, 0.0, 2.0});
    EXPECT_NEAR(std::abs(right.total[1] + left.total[1]), 0.0, 1e-9 * std::abs(left.total[1]));
    EXPECT_NEAR(std::abs(right.total[2] - left.total[2]), 0.0, 1e-9 * std::abs(left.total[2]));
    EXPECT_TRUE(m.condition_warnings({2.0, 270 * kDeg, 0.0, 2.0}).empty());
}
