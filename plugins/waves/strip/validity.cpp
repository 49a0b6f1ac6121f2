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
        w.push_back("not slender: length / equivalent diameter = " + fmt(m.length() / d) + " < " +
                    fmt(l.slender_ratio) +
                    "; strip theory's 2-D sections miss the 3-D flow around this body (a sphere's "
                    "inertia coefficient is 1.5, strips give 2)");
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
                                            double submergence, double k_max) {
    std::vector<std::string> w;
    const double r = m.max_section_radius();
    const double top = submergence - m.z_max(); // depth of the body's highest point
    if (top <= 0)
        w.push_back("out of the water: the body's top is " + fmt(-top) +
                    " m above the mean surface; loads are computed as if at the surface");
    else if (top < l.clearance_radii * r)
        w.push_back("near the surface: the body's top is " + fmt(top) + " m below it, under " +
                    fmt(l.clearance_radii) +
                    " section radii; the infinite-fluid section coefficients in use miss the free "
                    "surface");
    const double h = m.water().depth;
    if (std::isfinite(h)) {
        const double bottom =
            h - submergence + m.z_min(); // clearance under the body's lowest point
        if (bottom <= 0)
            w.push_back("below the bottom: the body reaches " + fmt(-bottom) +
                        " m under the sea floor at depth " + fmt(h) + " m");
        else if (bottom < l.clearance_radii * r)
            w.push_back("near the bottom: " + fmt(bottom) + " m of water under the body, under " +
                        fmt(l.clearance_radii) + " section radii");
    }
    if (k_max * r > l.kr_max)
        w.push_back("k r = " + fmt(k_max * r) + " is not small (above " + fmt(l.kr_max) +
                    "): the section is not small against the wavelength, and diffraction as added "
                    "mass times the incident flow is an approximation");
    return w;
}

std::string join_warnings(const std::vector<std::string> &w) {
    std::string s;
    for (const auto &x : w) s += (s.empty() ? "" : "; ") + x;
    return s;
}

} // namespace undertow::waves
