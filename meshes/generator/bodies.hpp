// The meshes Undertow ships, built from formulas so that every section
// radius is known: the REMUS 100 (Myring hull and four fins), a long
// cylinder, prolate spheroids and a sphere. Body frame FLU, metres.
#pragma once

#include <functional>
#include <vector>

#include "mesh_writer.hpp"

namespace undertow::meshes {

// A surface of revolution about x through the stations (ascending x) with
// radii r; ends with r > 0 are closed by flat caps, r = 0 ends are points.
Soup revolve(const std::vector<double> &x, const std::vector<double> &r, int around);

struct FinSpec {
    double angle_deg; // 0: +y (starboard plane is 180), 90: +z
    double x_mid;     // mid-chord, body x
    double root_r;    // radial start (inside the hull)
    double span, chord;
    double thickness; // NACA 00xx thickness ratio
};
Soup fin(const FinSpec &f, int chord_points, int span_points);

struct Remus {
    Soup hull, fins;
    // One fin as a file of its own, the upper rudder moved to x = 0: posed
    // at x = -0.66 m and rolled by -90, 0, 90, 180 degrees it is each of
    // the four fins.
    Soup fin_part;
    double cb_from_nose;                       // m aft of the nose face: the body origin
    std::vector<double> station_xi, station_r; // the hull's rings
};
Remus remus100(int around = 72);

Soup cylinder(double radius, double length, int around, int stations);
Soup prolate_spheroid(double half_length, double radius, int around, int stations);
Soup sphere(double radius, int around, int stations);

} // namespace undertow::meshes
