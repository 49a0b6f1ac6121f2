// A circle of radius r as n section panels, counter-clockwise with outward
// normals: the section tests' body.
#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include "undertow/waves/section.hpp"

namespace undertow::waves::testing {

inline std::vector<Panel> circle_panels(double r, int n) {
    constexpr double pi = std::numbers::pi;
    std::vector<Panel> panels;
    for (int i = 0; i < n; ++i) {
        Panel p;
        p.a = {r * std::cos(2 * pi * i / n), r * std::sin(2 * pi * i / n)};
        p.b = {r * std::cos(2 * pi * (i + 1) / n), r * std::sin(2 * pi * (i + 1) / n)};
        p.length = (p.b - p.a).norm();
        p.normal = Eigen::Vector2d((p.b - p.a).y(), -(p.b - p.a).x()) / p.length;
        p.contour = 0;
        panels.push_back(p);
    }
    return panels;
}

} // namespace undertow::waves::testing
