#include "wave_figures.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "render/figure.hpp"
#include "undertow/waves/linear_wave.hpp"

namespace undertow::mesh2forces {

namespace {

using namespace undertow::render;
constexpr double kPi = std::numbers::pi;
const char *kModeNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
const char *kModeUnits[6] = {"N/m", "N/m", "N/m", "N m/m", "N m/m", "N m/m"};
const Color kGreen{0.1f, 0.6f, 0.3f, 1};

std::string fmt(double v, const char *f = "%.3g") {
    char b[64];
    std::snprintf(b, sizeof b, f, v);
    return b;
}

} // namespace

std::vector<std::string> transfer_figures(const std::vector<SweepPoint> &sweep, double amplitude,
                                          const std::string &title, const std::string &dir) {
    std::vector<std::string> out;
    if (sweep.size() < 2) return out;
    for (int mode : {1, 2, 4, 5}) {
        std::vector<double> w;
        std::vector<double> amp[4], ph[4];
        for (const auto &p : sweep) {
            w.push_back(p.omega);
            const waves::ModeVector *t[4] = {&p.terms.froude_krylov, &p.terms.diffraction,
                                             &p.terms.fins, &p.terms.total};
            for (int k = 0; k < 4; ++k) {
                amp[k].push_back(amplitude * std::abs((*t[k])[mode]));
                ph[k].push_back(std::abs((*t[k])[mode]) > 0 ? std::arg((*t[k])[mode]) * 180 / kPi
                                                            : NAN);
            }
        }
        double amax = 0;
        for (auto &a : amp)
            for (double x : a) amax = std::max(amax, x);
        if (amax <= 0) amax = 1;
        Canvas c(1000, 900);
        c.clear(kWhite);
        const Color colors[4] = {kBlue, kOrange, kGreen, kBlack};
        const char *names[4] = {"Froude-Krylov", "diffraction", "fins", "total"};
        Axes top(c, 120, 70, 940, 440, w.front(), w.back(), 0, amax * 1.08);
        for (int k = 0; k < 4; ++k) top.line(w, amp[k], colors[k], k == 3 ? 2.6f : 1.8f);
        top.frame("wave frequency omega [rad/s]",
                  std::string(kModeNames[mode]) + " amplitude [" + kModeUnits[mode] + "]",
                  title + ": " + kModeNames[mode]);
        top.legend({{names[0], colors[0]},
                    {names[1], colors[1]},
                    {names[2], colors[2]},
                    {names[3], colors[3]}});
        // Each term's phase unwrapped along the sweep, so that one crossing
        // ±180° reads as the smooth curve it is, not as a jump across the plot.
        // Each term then takes the turn that puts it nearest the total, so
        // that two terms in phase are drawn together, not 360° apart.
        auto middle = [](const std::vector<double> &p) {
            std::vector<double> f;
            for (double x : p)
                if (std::isfinite(x)) f.push_back(x);
            if (f.empty()) return 0.0;
            std::nth_element(f.begin(), f.begin() + f.size() / 2, f.end());
            return f[f.size() / 2];
        };
        for (auto &p : ph) p = unwrap_degrees(p);
        const double total_middle = middle(ph[3]);
        double plo = 0, phi = 0;
        for (auto &p : ph) {
            const double turn = 360 * std::round((middle(p) - total_middle) / 360);
            for (double &x : p) x -= turn;
            for (double x : p)
                if (std::isfinite(x)) plo = std::min(plo, x), phi = std::max(phi, x);
        }
        plo = 90 * std::floor(plo / 90 - 0.1), phi = 90 * std::ceil(phi / 90 + 0.1);
        Axes bottom(c, 120, 520, 940, 820, w.front(), w.back(), plo, phi);
        bottom.y_tick_step(phi - plo > 720 ? 180 : 90);
        for (int k = 0; k < 4; ++k) bottom.crosses(w, ph[k], colors[k], k == 3 ? 5.0 : 3.5);
        bottom.frame("wave frequency omega [rad/s]", "phase lead over the crest [deg], unwrapped",
                     "");
        const std::string path = dir + "/transfer_" + kModeNames[mode] + ".png";
        c.save_png(path);
        out.push_back(path);
    }
    return out;
}

std::string strips_figure(const waves::VehicleBody &v, const std::string &title,
                          const std::string &dir) {
    const auto &m = v.mesh;
    const Eigen::Vector3d lo = m.min_corner(), hi = m.max_corner();
    const double pad = 0.05 * (hi.x() - lo.x());
    Canvas c(1200, 900);
    c.clear(kWhite);
    // Side (x, z) and plan (x, y) views of the mesh, strips as lines.
    auto view = [&](double py0, double py1, int axis, const char *ylabel, const char *t) {
        const double y0 = lo[axis] - pad, y1 = hi[axis] + pad;
        Axes ax(c, 120, py0, 1140, py1, lo.x() - pad, hi.x() + pad, y0, y1);
        std::vector<Point> tri;
        for (const auto &f : m.faces)
            for (int k = 0; k < 3; ++k)
                tri.push_back({ax.px(m.vertices[f[k]].x()), ax.py(m.vertices[f[k]][axis])});
        c.triangles(tri, Color{0.75f, 0.8f, 0.88f, 1});
        std::vector<Point> lines;
        for (const auto &s : v.sliced.sections) {
            double a = 1e9, b = -1e9;
            for (const auto &p : s.panels) {
                const double u = axis == 2 ? p.a.y() : p.a.x();
                a = std::min(a, u), b = std::max(b, u);
            }
            if (a > b) continue;
            lines.push_back({ax.px(s.x), ax.py(a)});
            lines.push_back({ax.px(s.x), ax.py(b)});
        }
        c.segments(lines, kBlue, 1.2f);
        std::vector<double> fx, fy;
        for (const auto &f : v.model->fins())
            fx.push_back(f.position.x()), fy.push_back(f.position[axis]);
        ax.crosses(fx, fy, kRed, 7);
        ax.frame("body x (forward) [m]", ylabel, t);
    };
    view(60, 420, 2, "body z (up) [m]",
         (title + ": " + std::to_string(v.sliced.sections.size()) +
          " strips (blue), fins' lift points (red)")
             .c_str());
    view(490, 830, 1, "body y (left) [m]", "plan view");
    const std::string path = dir + "/strips.png";
    c.save_png(path);
    return path;
}

std::string section_figure(const waves::VehicleBody &v, const std::string &dir) {
    // The section with the most contours (through the fins, on the REMUS;
    // where parts overlap, on a mesh like the ECA A9's).
    const waves::Section *best = &v.sliced.sections.front();
    for (const auto &s : v.sliced.sections)
        if (s.contours.size() > best->contours.size() ||
            (s.contours.size() == best->contours.size() && s.area > best->area))
            best = &s;
    double r = 1e-9;
    for (const auto &k : best->contours)
        for (const auto &p : k.points) r = std::max({r, std::fabs(p.x()), std::fabs(p.y())});
    r *= 1.2;
    Canvas c(1800, 900);
    c.clear(kWhite);
    // Left: every part's cut on its own, each loop with its own outward
    // normals, as a section would be if the parts were summed: an overlap
    // counts twice and a fin's normals point into the hull. Right: the
    // union's boundary, which the loads are integrated over.
    Axes cuts(c, 110, 70, 860, 820, -r, r, -r, r);
    Axes uni(c, 1000, 70, 1750, 820, -r, r, -r, r);
    std::vector<Point> tri;
    for (const auto &k : best->contours)
        for (size_t i = 0; i < k.points.size(); ++i) {
            const auto &p = k.points[i], &q = k.points[(i + 1) % k.points.size()];
            tri.push_back({uni.px(k.centroid.x()), uni.py(k.centroid.y())});
            tri.push_back({uni.px(p.x()), uni.py(p.y())});
            tri.push_back({uni.px(q.x()), uni.py(q.y())});
        }
    c.triangles(tri, Color{0.85f, 0.88f, 0.93f, 1});
    std::vector<double> cx, cy, cu, cv;
    for (const auto &k : best->contours) {
        std::vector<double> ys, zs;
        for (const auto &p : k.points) ys.push_back(p.x()), zs.push_back(p.y());
        ys.push_back(k.points.front().x()), zs.push_back(k.points.front().y());
        cuts.line(ys, zs, k.appendage ? kOrange : kBlue, 2.0f);
        uni.line(ys, zs, Color{0.75f, 0.75f, 0.75f, 1}, 1.0f);
        // Counter-clockwise loops: the outward normal is the edge turned clockwise.
        const size_t step = std::max<size_t>(1, k.points.size() / 48);
        for (size_t i = 0; i < k.points.size(); i += step) {
            const auto &p = k.points[i], &q = k.points[(i + 1) % k.points.size()];
            const Eigen::Vector2d t = q - p;
            if (t.norm() <= 0) continue;
            const Eigen::Vector2d m = 0.5 * (p + q),
                                  n = Eigen::Vector2d(t.y(), -t.x()).normalized();
            cx.push_back(m.x()), cy.push_back(m.y()), cu.push_back(n.x()), cv.push_back(n.y());
        }
    }
    cuts.arrows(cx, cy, cu, cv, 0.06 * r, kRed);
    std::vector<double> xs, ys, us, vs;
    for (const auto &p : best->panels) {
        const Eigen::Vector2d m = p.midpoint();
        xs.push_back(m.x()), ys.push_back(m.y()), us.push_back(p.normal.x()),
            vs.push_back(p.normal.y());
    }
    uni.line({}, {}, kBlack);
    for (const auto &p : best->panels)
        uni.line({p.a.x(), p.b.x()}, {p.a.y(), p.b.y()}, kBlack, 2.2f);
    uni.arrows(xs, ys, us, vs, 0.06 * r, kRed);
    cuts.frame("body y (left) [m]", "body z (up) [m]",
               "x = " + fmt(best->x, "%.3f") + " m: " + std::to_string(best->contours.size()) +
                   " cuts, one per part (hull blue, appendages orange), each with its own normals");
    uni.frame("body y (left) [m]", "body z (up) [m]",
              "the union's boundary (black), " + std::to_string(best->panels.size()) +
                  " panels, normals into the water (red)");
    c.text(110, 880,
           "Left: the parts cut on their own overlap and point normals into each other; right: "
           "the section the loads are integrated over (area " +
               fmt(best->area * 1e4, "%.1f") + " cm2).",
           14, kGrey);
    const std::string path = dir + "/section.png";
    c.save_png(path);
    return path;
}

std::string pressure_figure(const waves::Water &water, double amplitude, const std::string &dir) {
    Canvas c(1000, 800);
    c.clear(kWhite);
    const double zmax = 30;
    Axes ax(c, 130, 70, 760, 730, 0, water.density * water.gravity * amplitude * 1.05, -zmax, 0);
    const Color colors[4] = {kBlue, kOrange, kGreen, kRed};
    std::vector<LegendEntry> legend;
    int i = 0;
    for (double omega : {0.5, 1.0, 1.5, 2.5}) {
        const auto w = waves::RegularWave::make(amplitude, omega, 0.0, water.depth);
        std::vector<double> p, z;
        for (int j = 0; j <= 300; ++j) {
            const double zz = -zmax * j / 300.0;
            z.push_back(zz);
            p.push_back(water.density * water.gravity * amplitude * w.C(zz));
        }
        ax.line(p, z, colors[i], 2.0f);
        legend.push_back(
            {"omega " + fmt(omega) + " rad/s, lambda " + fmt(2 * kPi / w.k, "%.1f") + " m",
             colors[i]});
        ++i;
    }
    ax.frame("dynamic pressure amplitude rho g A C(z) [Pa]", "depth z [m]",
             "pressure against submergence, A = " + fmt(amplitude) + " m, " +
                 (std::isfinite(water.depth) ? "depth " + fmt(water.depth) + " m"
                                             : std::string("deep water")));
    ax.legend(legend);
    const std::string path = dir + "/pressure_submergence.png";
    c.save_png(path);
    return path;
}

} // namespace undertow::mesh2forces

namespace undertow::mesh2forces {

namespace {

struct AgainstLines {
    std::vector<double> omega, ratio, dphase;
};

// Per heading, the total load of `mode` against the database's, skipping
// loads under a thousandth of the mode's largest (zero by symmetry).
std::vector<std::pair<double, AgainstLines>> against_lines(const nlohmann::json &against,
                                                           int mode) {
    double largest = 0;
    auto z = [](const nlohmann::json &v) {
        return std::complex<double>(v[0].get<double>(), v[1].get<double>());
    };
    for (const auto &p : against["points"])
        largest = std::max(largest, std::abs(z(p["modes"][mode]["total"]["database"])));
    std::vector<std::pair<double, AgainstLines>> out;
    for (const auto &p : against["points"]) {
        const double h = p["heading_deg"].get<double>();
        auto it = std::find_if(out.begin(), out.end(), [&](const auto &e) { return e.first == h; });
        if (it == out.end()) it = out.insert(out.end(), {h, {}});
        const auto a = z(p["modes"][mode]["total"]["strips"]),
                   b = z(p["modes"][mode]["total"]["database"]);
        if (!(std::abs(b) >= 1e-3 * largest) || largest == 0) continue;
        it->second.omega.push_back(p["omega_rad_s"].get<double>());
        it->second.ratio.push_back(std::abs(a) / std::abs(b));
        it->second.dphase.push_back(std::arg(a / b) * 180 / kPi);
    }
    std::sort(out.begin(), out.end(),
              [](const auto &x, const auto &y) { return x.first < y.first; });
    return out;
}

} // namespace

std::string against_figure(const nlohmann::json &against, const nlohmann::json &compared,
                           const std::string &setting, const std::string &other_setting,
                           const std::string &dir) {
    const Color colours[8] = {
        kBlue, kOrange, kRed, kGreen, {0.5f, 0.3f, 0.7f, 1}, kBlack, kGrey, {0.6f, 0.4f, 0.1f, 1}};
    const int modes[4] = {1, 2, 4, 5};
    double wmax = 0;
    for (const auto &p : against["points"]) wmax = std::max(wmax, p["omega_rad_s"].get<double>());
    Canvas canvas(1600, 1540);
    canvas.clear(kWhite);
    for (int m = 0; m < 4; ++m) {
        const int j = modes[m];
        const auto lines = against_lines(against, j);
        const auto others = compared.is_null() ? decltype(lines){} : against_lines(compared, j);
        // The range the data need, within 0-3 and ±180°: a user's vehicle
        // may be far off where the shared cases are within a few percent.
        double r0 = 0.9, r1 = 1.1, p1 = 5;
        for (const auto *set : {&lines, &others})
            for (const auto &[h, l] : *set) {
                for (double r : l.ratio) r0 = std::min(r0, r), r1 = std::max(r1, r);
                for (double d : l.dphase) p1 = std::max(p1, std::fabs(d));
            }
        r0 = std::max(0.0, r0 - 0.05), r1 = std::min(3.0, r1 + 0.05),
        p1 = std::min(180.0, p1 * 1.15);
        const double top = 100 + 360 * m; // room above for the legend's rows
        Axes ratio(canvas, 110, top, 760, top + 270, 0, wmax * 1.05, r0, r1);
        Axes phase(canvas, 900, top, 1550, top + 270, 0, wmax * 1.05, -p1, p1);
        std::vector<LegendEntry> legend;
        for (size_t h = 0; h < lines.size(); ++h) {
            const Color c = colours[h % 8];
            ratio.line(lines[h].second.omega, lines[h].second.ratio, c, 2.0f);
            phase.line(lines[h].second.omega, lines[h].second.dphase, c, 2.0f);
            legend.push_back({"heading " + fmt(lines[h].first, "%.0f") + " deg", c});
        }
        for (size_t h = 0; h < others.size(); ++h) {
            ratio.crosses(others[h].second.omega, others[h].second.ratio, colours[h % 8], 5.0);
            phase.crosses(others[h].second.omega, others[h].second.dphase, colours[h % 8], 5.0);
        }
        ratio.frame("wave frequency omega [rad/s]",
                    std::string("|model| / |database|, ") + kModeNames[j],
                    std::string("total ") + kModeNames[j] + " load against the database");
        phase.frame("wave frequency omega [rad/s]", "phase error [deg]",
                    std::string("total ") + kModeNames[j] + " phase, model - database");
        if (m == 0) {
            legend.push_back({"corrections " + setting, kBlack, Mark::Line});
            if (!compared.is_null())
                legend.push_back({"corrections " + other_setting, kBlack, Mark::Cross});
            ratio.legend(legend);
        }
    }
    canvas.text(110, 1515,
                "lines: corrections " + setting +
                    (compared.is_null()
                         ? std::string()
                         : "; crosses: corrections " + other_setting + " (--compare)") +
                    ". Database: " + against["database"].get<std::string>() + ", " +
                    fmt(against["submergence_m"].get<double>()) + " m down, zero speed.",
                14, kGrey);
    const std::string file = dir + "/against_database.png";
    canvas.save_png(file);
    return file;
}

} // namespace undertow::mesh2forces
