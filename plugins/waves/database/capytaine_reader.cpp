// Capytaine's NetCDF dataset (FORMATS.md in the shared BEM folder; Capytaine's
// `separate_complex_values` export): every dimension is found by name, the
// complex parts by the `complex` labels, the dofs by their names.
#include <netcdf.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>

#include "undertow/sdk/error.hpp"
#include "undertow/sdk/netcdf_file.hpp"
#include "undertow/sdk/regular_file.hpp"
#include "undertow/waves/hydro_database.hpp"
#include "undertow/waves/linear_wave.hpp"

namespace undertow::waves {

namespace {

constexpr const char *kDofNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// Values a variable may hold for a file of `bytes` (two values a byte allow
// sixteenfold compression of doubles, beyond what zlib does to hydrodynamic
// coefficients), within what a database can hold (a thousand frequencies,
// 360 headings, 6 modes and two parts is 4.3 million).
size_t most_values(size_t bytes) {
    return std::min(size_t{1} << 24, std::max(size_t{1} << 16, 2 * bytes));
}

unsigned long long copy_bytes_for(const std::string &path) {
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(path, ec);
    return 16ull * sizeof(double) * most_values(ec ? 0 : static_cast<size_t>(bytes));
}

class Dataset : public NetcdfFile {
  public:
    // A NetCDF-4 file's classic copy holds at most what the checks below let
    // a variable hold, for each of the dozen variables a database has.
    explicit Dataset(std::string path)
        : NetcdfFile(path, copy_bytes_for(path), "a hydrodynamic database") {
        std::error_code ec;
        file_bytes_ = static_cast<size_t>(std::filesystem::file_size(this->path(), ec));
        if (ec) file_bytes_ = 0;
    }

    // The whole variable as doubles, after checking that its dimensions are
    // exactly `want` (in any order); `stride` gets each wanted dimension's
    // stride in the returned array.
    std::vector<double> doubles(const std::string &name, const std::vector<std::string> &want,
                                std::vector<size_t> *stride = nullptr) const {
        const int v = var(name);
        nc_type type = 0;
        nc_inq_vartype(id(), v, &type);
        if (type != NC_DOUBLE && type != NC_FLOAT) fail(name, "not a floating-point variable");
        const auto have = dims(name);
        if (have.size() != want.size())
            fail(name, "has " + std::to_string(have.size()) + " dimensions, expected " +
                           std::to_string(want.size()) + join(want));
        // A damaged file can claim any length (HDF5 then serves fill values
        // lazily): the product is checked factor by factor, before anything
        // is allocated or read (most_values).
        const size_t kMostValues = most_values(file_bytes_);
        size_t total = 1;
        std::vector<size_t> len(have.size()), st(have.size());
        for (size_t i = 0; i < have.size(); ++i) len[i] = dim_length(have[i]);
        for (size_t i = have.size(); i-- > 0;) {
            st[i] = total;
            if (len[i] > 0 && total > kMostValues / len[i])
                fail(name, "is too large for a hydrodynamic database (over " +
                               std::to_string(kMostValues) + " values for a file of " +
                               std::to_string(file_bytes_) + " bytes)");
            total *= len[i];
        }
        if (stride) stride->assign(want.size(), 0);
        for (size_t w = 0; w < want.size(); ++w) {
            const auto it = std::find(have.begin(), have.end(), want[w]);
            if (it == have.end())
                fail(name, "has no dimension " + want[w] + " (its dimensions:" + join(have) + ")");
            if (stride) (*stride)[w] = st[static_cast<size_t>(it - have.begin())];
        }
        std::vector<double> out(total);
        if (total && nc_get_var_double(id(), v, out.data()) != NC_NOERR) fail(name, "unreadable");
        for (size_t i = 0; i < total; ++i)
            if (std::isnan(out[i]))
                fail(name, "a missing value (NaN) at flat index " + std::to_string(i));
        return out;
    }
    double scalar(const std::string &name) const { return doubles(name, {}).at(0); }
    std::vector<std::string> strings(const std::string &name) const {
        const int v = var(name);
        nc_type type = 0;
        nc_inq_vartype(id(), v, &type);
        const auto d = dims(name);
        // NetCDF-4's strings arrive here as characters with a trailing
        // length dimension (the classic copy, netcdf_probe.hpp).
        if (type == NC_CHAR && d.size() == 2) {
            const size_t n = dim_length(d[0]), width = dim_length(d[1]);
            if (n > 64) fail(name, "too many labels");
            if (width > 4096) fail(name, "labels longer than 4096 characters");
            std::vector<char> text(n * width + 1, '\0');
            if (n * width > 0 && nc_get_var_text(id(), v, text.data()) != NC_NOERR)
                fail(name, "unreadable");
            std::vector<std::string> out;
            for (size_t i = 0; i < n; ++i)
                out.emplace_back(std::string(&text[i * width], width).c_str());
            return out;
        }
        if (type != NC_STRING) fail(name, "not a string variable");
        if (d.size() != 1) fail(name, "expected one dimension");
        const size_t n = dim_length(d[0]);
        if (n > 64) fail(name, "too many labels");
        std::vector<char *> raw(n, nullptr);
        if (n && nc_get_var_string(id(), v, raw.data()) != NC_NOERR) fail(name, "unreadable");
        std::vector<std::string> out;
        for (char *s : raw) out.emplace_back(s ? s : "");
        if (n) nc_free_string(n, raw.data());
        return out;
    }

  private:
    static std::string join(const std::vector<std::string> &v) {
        std::string s;
        for (const auto &x : v) s += " " + x;
        return s;
    }
    size_t file_bytes_ = 0; // what the file's claims are checked against
};

std::string lower(std::string s) {
    for (char &c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

// Index in the file of each of the six modes, from the labels.
std::array<size_t, 6> dof_order(const Dataset &ds, const std::string &var) {
    const auto names = ds.strings(var);
    if (names.size() != 6)
        ds.fail(var, std::to_string(names.size()) +
                         " dofs: only one rigid body's six (Surge ... Yaw) can be read");
    std::array<size_t, 6> at{};
    for (size_t j = 0; j < 6; ++j) {
        const auto it = std::find_if(names.begin(), names.end(), [&](const std::string &n) {
            return lower(n) == kDofNames[j];
        });
        if (it == names.end())
            ds.fail(var, std::string("no dof named ") + kDofNames[j] + " (a rigid body's six)");
        at[j] = static_cast<size_t>(it - names.begin());
    }
    return at;
}

} // namespace

namespace {

HydroDatabase read_dataset(const std::string &path) {
    Dataset ds(path);
    HydroDatabase db;
    db.source = path;

    for (const char *v : {"rho", "g", "water_depth", "forward_speed"})
        if (ds.dims(v).size() != 0)
            ds.fail(v, "is a dimension (several values were run): keep one with xarray's sel()");
    db.water.density = ds.scalar("rho");
    db.water.gravity = ds.scalar("g");
    const double h = ds.scalar("water_depth");
    db.water.depth = std::isinf(h) ? std::numeric_limits<double>::infinity() : h;
    if (!(db.water.density > 0) || !(db.water.gravity > 0) || !(db.water.depth > 0))
        ds.fail("rho, g, water_depth", "must be positive");
    if (ds.scalar("forward_speed") != 0)
        ds.fail("forward_speed", "not zero: only zero-speed databases are read");

    // The frequency: ω itself, or the form the file was run in.
    std::string fdim;
    for (const char *d : {"omega", "period", "freq", "wavenumber", "wavelength"})
        if (ds.has(d) && ds.dims(d) == std::vector<std::string>{d}) {
            fdim = d;
            break;
        }
    if (fdim.empty())
        ds.fail("omega", "no frequency dimension (omega, period, freq, wavenumber, wavelength)");
    std::vector<double> f = ds.doubles(fdim, {fdim});
    std::vector<double> omega(f.size());
    for (size_t i = 0; i < f.size(); ++i) {
        const double x = f[i];
        if (fdim == "omega")
            omega[i] = x;
        else if (fdim == "period")
            omega[i] = x == 0 ? INFINITY : 2 * std::numbers::pi / x;
        else if (fdim == "freq")
            omega[i] = 2 * std::numbers::pi * x;
        else {
            const double k =
                fdim == "wavenumber" ? x : (x == 0 ? INFINITY : 2 * std::numbers::pi / x);
            omega[i] =
                std::isinf(k)
                    ? INFINITY
                    : std::sqrt(db.water.gravity * k *
                                (std::isinf(db.water.depth) ? 1.0 : std::tanh(k * db.water.depth)));
        }
        if (!(omega[i] >= 0)) ds.fail(fdim, "negative or missing frequency");
    }

    const std::string bdim = "wave_direction";
    const auto beta = ds.doubles(bdim, {bdim});
    const std::string unit = lower(ds.text_attribute(bdim, "units"));
    double to_rad = 0;
    if (unit == "rad" || unit == "radian" || unit == "radians")
        to_rad = 1;
    else if (unit == "deg" || unit == "degree" || unit == "degrees")
        to_rad = std::numbers::pi / 180;
    else
        ds.fail(bdim,
                "units \"" + unit + "\": the direction convention cannot be told (rad or deg)");

    const auto inf = dof_order(ds, "influenced_dof");
    const auto rad = dof_order(ds, "radiating_dof");
    const auto parts = ds.strings("complex");
    if (parts.size() != 2 || lower(parts[0]) != "re" || lower(parts[1]) != "im")
        ds.fail("complex", "labels must be \"re\" \"im\"");

    // The phase reference: the elevation above the rotation centre, which is
    // the body origin; Capytaine refers phases to the world origin.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    if (ds.has("rotation_center")) {
        const auto rc = ds.doubles("rotation_center", {"space_coordinate"});
        if (rc.size() != 3) ds.fail("rotation_center", "needs three coordinates");
        centre = Eigen::Vector3d(rc[0], rc[1], rc[2]);
    } else
        ds.fail("rotation_center", "missing: the point the moments are about");
    db.submergence = -centre.z();
    if (!(db.submergence > 0)) ds.fail("rotation_center", "z must be below the surface (z < 0)");

    const size_t nw = omega.size(), nb = beta.size();
    std::vector<size_t> sa, sb;
    const auto a = ds.doubles("added_mass", {fdim, "influenced_dof", "radiating_dof"}, &sa);
    const auto b = ds.doubles("radiation_damping", {fdim, "influenced_dof", "radiating_dof"}, &sb);
    struct Complex {
        std::vector<double> v;
        std::vector<size_t> s;
    };
    auto complex_var = [&](const char *name) {
        Complex c;
        c.v = ds.doubles(name, {"complex", fdim, bdim, "influenced_dof"}, &c.s);
        return c;
    };
    const bool has_fk = ds.has("Froude_Krylov_force"), has_d = ds.has("diffraction_force");
    if (has_fk != has_d)
        ds.fail(has_fk ? "diffraction_force" : "Froude_Krylov_force",
                "missing beside the other part");
    db.split = has_fk;
    Complex fk, dif, exc;
    if (db.split) {
        fk = complex_var("Froude_Krylov_force");
        dif = complex_var("diffraction_force");
    }
    const bool has_exc = ds.has("excitation_force");
    if (has_exc) exc = complex_var("excitation_force");
    if (!db.split && !has_exc)
        ds.fail("excitation_force", "missing, and no Froude_Krylov_force and diffraction_force");

    // Order: ascending ω, the infinite frequency kept apart.
    std::vector<size_t> order(nw);
    for (size_t i = 0; i < nw; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t x, size_t y) { return omega[x] < omega[y]; });
    std::vector<size_t> border(nb);
    std::vector<double> bnorm(nb);
    for (size_t i = 0; i < nb; ++i) {
        border[i] = i;
        const double r = std::remainder(beta[i] * to_rad, 2 * std::numbers::pi);
        bnorm[i] = r < 0 ? r + 2 * std::numbers::pi : r;
    }
    std::sort(border.begin(), border.end(),
              [&](size_t x, size_t y) { return bnorm[x] < bnorm[y]; });
    for (size_t i = 0; i < nb; ++i) db.heading.push_back(bnorm[border[i]]);

    auto matrix = [&](const std::vector<double> &v, const std::vector<size_t> &s, size_t w) {
        Matrix6d m;
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j)
                m(i, j) = v[w * s[0] + inf[static_cast<size_t>(i)] * s[1] +
                            rad[static_cast<size_t>(j)] * s[2]];
        return m;
    };
    auto load = [&](const Complex &c, size_t w, size_t bi) {
        ModeVector x{};
        // Capytaine's e^{-iωt} to e^{+iωt}: the conjugate; then the phase
        // referred to the elevation above the body origin.
        const double k =
            std::isinf(omega[w]) ? 0 : wave_number(omega[w], db.water.depth, db.water.gravity);
        const double d = centre.x() * std::cos(bnorm[bi]) + centre.y() * std::sin(bnorm[bi]);
        const cplx shift = std::polar(1.0, k * d);
        for (size_t j = 0; j < 6; ++j) {
            const size_t o = w * c.s[1] + bi * c.s[2] + inf[j] * c.s[3];
            x[j] = std::conj(cplx(c.v[o], c.v[o + c.s[0]])) * shift;
        }
        return x;
    };
    for (size_t oi : order) {
        if (omega[oi] == 0)
            ds.fail(fdim, "holds ω = 0: the zero-frequency limit is not read (remove it)");
        if (std::isinf(omega[oi])) {
            db.added_mass_infinite = matrix(a, sa, oi);
            continue;
        }
        db.omega.push_back(omega[oi]);
        db.added_mass.push_back(matrix(a, sa, oi));
        db.damping.push_back(matrix(b, sb, oi));
        for (size_t bi : border) {
            if (db.split) {
                db.froude_krylov.push_back(load(fk, oi, bi));
                db.diffraction.push_back(load(dif, oi, bi));
                ModeVector e{};
                for (int j = 0; j < 6; ++j)
                    e[j] = db.froude_krylov.back()[j] + db.diffraction.back()[j];
                db.excitation.push_back(has_exc ? load(exc, oi, bi) : e);
            } else
                db.excitation.push_back(load(exc, oi, bi));
        }
    }
    if (ds.has("hydrostatic_stiffness")) {
        std::vector<size_t> sc;
        const auto c =
            ds.doubles("hydrostatic_stiffness", {"influenced_dof", "radiating_dof"}, &sc);
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j)
                db.hydrostatics(i, j) =
                    c[inf[static_cast<size_t>(i)] * sc[0] + rad[static_cast<size_t>(j)] * sc[1]];
    }
    if (ds.has("disp_mass")) {
        const double m = ds.scalar("disp_mass");
        if (std::isfinite(m) && m > 0) db.displaced_volume = m / db.water.density;
    }
    check_database(db);
    return db;
}

} // namespace

HydroDatabase read_capytaine(const std::string &path) {
    require_regular_file(path, "BEM database");
    return read_dataset(path);
}

} // namespace undertow::waves
