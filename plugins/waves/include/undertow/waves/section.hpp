// A strip section: what one plane x = const cuts out of the body, as closed
// contours in the section plane (y, z of body FLU, metres), and the boundary
// panels the loads are integrated over.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace undertow::waves {

// A straight piece of a section's wetted boundary. The normal points out of
// the body into the water.
struct Panel {
    Eigen::Vector2d a, b; // (y, z)
    Eigen::Vector2d normal;
    double length = 0;
    int contour = -1; // index into Section::contours
    Eigen::Vector2d midpoint() const { return 0.5 * (a + b); }
};

struct Contour {
    std::vector<Eigen::Vector2d> points; // closed loop, counter-clockwise in (y, z)
    int part = -1;                       // connected part of the mesh it was cut from
    bool appendage = false;              // cut from a part other than the main hull
    bool closed_by_gap = false;          // the cut was open (open mesh edges) and was closed
    double area = 0;                     // m², positive
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
};

struct Section {
    double x = 0;     // plane position, body FLU, m
    double width = 0; // strip width along x, m
    std::vector<Contour> contours;
    // The union's boundary: panels of every contour except the parts that lie
    // inside another contour (a fin root inside the hull).
    std::vector<Panel> panels;
    double area = 0; // of the union, m²
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    double max_radius = 0; // largest distance of a boundary point from the centroid, m
};

} // namespace undertow::waves
