#include "undertow/waves/validity.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace undertow::waves {

namespace {
std::string fmt(double v, int digits = 3) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    return b;
}
double equivalent_diameter(const StripModel &m) {
    double area = 0;
    for (const auto &s : m.sections()) area = std::max(area, s.area);
    return 2.0 * std::sqrt(area / std::numbers::pi);
}
} // namespace

std::vector<std::string> body_warnings(const StripModel &m, const ValidityLimits &l) {
    std::vector<std::string> w;
    const double d = equivalent_diameter(m);
    if (d > 0 && m.length() / d < l.slender_ratio)
        w.push_back(
            "not slender: length / equivalent diameter = " + fmt(m.length() / d) + " < " +
            fmt(l.slender_ratio) +
            (m.flow() ? "; the zero-speed loads are corrected in 3-D, but the forward-speed terms "
                        "are strip theory's and the sections' Froude-Krylov sway and heave assume "
                        "a slender body"
                      : "; strip theory's 2-D sections miss the 3-D flow around this body (a "
                        "sphere's inertia coefficient is 1.5, strips give 2)"));
    for (auto &c : cross_check_warnings(m, l)) w.push_back(std::move(c));
    // GMRES stops at 400 iterations: a solve that got there unconverged
    // (panels of a sliver or a sheet) must not pass unsaid.
    if (m.flow() && !(m.flow()->report().residual < 1e-6))
        w.push_back("the 3-D solution did not converge: relative residual " +
                    fmt(m.flow()->report().residual) + " after " +
                    std::to_string(m.flow()->report().iterations) +
                    " iterations; its diffraction, added mass and damping are not to be trusted "
                    "(\"corrections\": \"none\" gives strips alone)");
    // The panels' own error, measured: the solve repeated on half as many
    // panels changes a diagonal added mass by more than 2 %.
    if (m.flow()) {
        const FlowConvergence c = m.flow()->convergence();
        static const char *modes[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
        if (c.solved && c.largest_change > 0.02)
            w.push_back("the 3-D solution has not converged: the " + std::string(modes[c.mode]) +
                        " added mass changes by " + fmt(100 * c.largest_change) + " % between " +
                        std::to_string(m.flow()->report().panels) + " and " +
                        std::to_string(m.flow()->report().coarse_panels) +
                        " panels (Richardson estimate " + fmt(c.richardson(c.mode, c.mode)) +
                        " against " + fmt(m.flow()->added_mass()(c.mode, c.mode)) +
                        "); raise flow_panels or give a finer mesh");
    }
    return w;
}

std::vector<std::string> cross_check_warnings(const StripModel &m, const ValidityLimits &l) {
    std::vector<std::string> w;
    if (m.sections().empty() || !(m.length() > 0)) return w;
    // Quartering waves six body lengths long (long enough that no phase
    // along the body cancels the load), the body a length down: the strips'
    // Froude-Krylov sway and heave against the mesh's own integral, which on
    // a closed body are the same load.
    const double k = 1.0 / m.length();
    const double omega = std::sqrt(m.water().gravity * k * std::tanh(k * m.water().depth));
    const auto [strips, mesh] = m.froude_krylov({omega, std::numbers::pi / 4, 0.0, m.length()});
    double worst = 0;
    int mode = 2;
    for (int j : {1, 2}) {
        const double ref = std::abs(mesh[j]);
        if (!(ref > 0)) continue;
        const double gap = std::abs(strips[j] - mesh[j]) / ref;
        if (gap > worst) worst = gap, mode = j;
    }
    if (!(worst > l.cross_check)) return w;
    // Where: the strips whose section area times width departs from the
    // mesh's volume between their planes.
    const std::vector<double> v = m.strip_volumes_from_mesh();
    double largest = 0;
    for (double x : v) largest = std::max(largest, std::fabs(x));
    std::string where;
    int named = 0, off = 0;
    for (size_t i = 0; i < v.size(); ++i) {
        const Section &s = m.sections()[i];
        const double strip = s.area * s.width;
        if (std::fabs(strip - v[i]) <= l.cross_check * std::max(std::fabs(v[i]), 0.05 * largest))
            continue;
        ++off;
        if (named++ < 6)
            where += (where.empty() ? "" : ", ") + std::string("x = ") + fmt(s.x) + " m (" +
                     fmt(strip / (v[i] != 0 ? v[i] : 1), 3) + " x)";
    }
    // Overlapping parts (a fin through the hull, a mast standing in it): the
    // sections are cut from their union, the mesh's own integral runs over
    // every part's faces and counts the overlap twice.
    double mesh_volume = 0, union_volume = 0;
    for (size_t i = 0; i < v.size(); ++i) {
        mesh_volume += v[i];
        union_volume += m.sections()[i].area * m.sections()[i].width;
    }
    std::string overlap;
    if (mesh_volume - union_volume > l.cross_check * mesh_volume)
        overlap = " The mesh's parts overlap: their volumes add up to " + fmt(mesh_volume, 4) +
                  " m^3, their union (what the sections cut) holds " + fmt(union_volume, 4) +
                  " m^3; the mesh's integral counts the overlap twice, so part of the gap is "
                  "the mesh's, not the strips'.";
    w.push_back("cross-check failed: the strips' Froude-Krylov " +
                std::string(mode == 1 ? "sway" : "heave") +
                " differs from the mesh's own 3-D "
                "integral by " +
                fmt(100 * worst) + " % (limit " + fmt(100 * l.cross_check) +
                " %); the loads of this mesh are not to be trusted. " +
                (off ? std::to_string(off) +
                           " strip(s) where the section area times the width "
                           "departs from the mesh's volume between the planes: " +
                           where
                     : std::string("no strip's area departs from the mesh's volume")) +
                overlap);
    return w;
}

std::vector<std::string> coefficient_warnings(const StripModel &m, bool deep_free_surface) {
    std::vector<std::string> w;
    if (deep_free_surface && std::isfinite(m.water().depth))
        w.push_back(
            "deep-water free-surface section coefficients are in use in water of finite depth " +
            fmt(m.water().depth) + " m (finite-depth coefficients are not built)");
    return w;
}

std::vector<std::string> condition_warnings(const StripModel &m, const ValidityLimits &l,
                                            double submergence, double k_max, double tabulated_at) {
    std::vector<std::string> w;
    const double r = m.max_section_radius();
    const double top = submergence - m.z_max(); // depth of the body's highest point
    if (top <= 0)
        w.push_back("out of the water: the body's top is " + fmt(-top) +
                    " m above the mean surface; loads are computed as if at the surface");
    else if (top < l.clearance_radii * r) {
        // The free surface is in the loads when the 3-D free-surface solution
        // applies at the depth they were computed for, and that is this one
        // (within a tenth).
        const double at = std::isnan(tabulated_at) ? submergence : tabulated_at;
        const bool applies = m.free_surface_applies(at);
        const bool here = std::fabs(at - submergence) <= 0.1 * submergence;
        if (!(applies && here))
            w.push_back(
                "near the surface: the body's top is " + fmt(top) + " m below it, under " +
                fmt(l.clearance_radii) +
                (!m.flow() ? " section radii; the infinite-fluid section coefficients in use "
                             "miss the free surface"
                 : applies ? " section radii; the time-domain table is for the nominal "
                             "submergence of " +
                                 fmt(at) + " m, and its free surface for that depth"
                           : " section radii; the 3-D potentials in use have no free surface "
                             "(free_surface_3d is off)"));
    }
    const double h = m.water().depth;
    if (std::isfinite(h)) {
        const double bottom =
            h - submergence + m.z_min(); // clearance under the body's lowest point
        if (bottom <= 0)
            w.push_back("below the bottom: the body reaches " + fmt(-bottom) +
                        " m under the sea floor at depth " + fmt(h) + " m");
        else if (bottom < l.clearance_radii * r)
            w.push_back("near the bottom: " + fmt(bottom) + " m of water under the body, under " +
                        fmt(l.clearance_radii) + " section radii" +
                        (m.free_surface_applies(submergence)
                             ? "; the 3-D potentials hold the floor, the strips' forward-speed "
                               "terms and fin lift do not"
                             : ""));
    }
    // The 3-D diffraction holds for any k r; only the strips' assumes it small.
    if (!m.flow() && k_max * r > l.kr_max)
        w.push_back("k r = " + fmt(k_max * r) + " is not small (above " + fmt(l.kr_max) +
                    "): the section is not small against the wavelength, and diffraction as added "
                    "mass times the incident flow is an approximation");
    return w;
}

std::vector<std::string> mean_load_warnings(const MeanLoadReport &r, const Water &water,
                                            double speed) {
    std::vector<std::string> w;
    if (!r.free_surface)
        w.push_back(std::string("mean load: the scattered flow is the unbounded fluid's (") +
                    (std::isfinite(water.depth) ? "finite depth" : "free_surface_3d off") +
                    "), the free surface and the floor only in the incident wave: near the "
                    "surface it is off by up to 40 % (docs/waves.md)");
    if (speed != 0)
        w.push_back("mean load: at zero speed; the speed " + fmt(speed) + " m/s is not in it");
    if (r.residual > 1e-6)
        w.push_back("mean load: the scattering solve stopped at relative residual " +
                    fmt(r.residual));
    return w;
}

std::string join_warnings(const std::vector<std::string> &w) {
    std::string s;
    for (const auto &x : w) s += (s.empty() ? "" : "; ") + x;
    return s;
}

} // namespace undertow::waves
