// Latitude and longitude to the local ENU frame about an origin: a local
// tangent plane with the WGS84 radii of curvature at the origin. East is
// separable from north, so a lon/lat grid stays rectilinear in metres.
// Its error grows as (distance / 6400 km)²: 0.1 % at 200 km.
#pragma once

#include <cmath>

namespace undertow::currents {

struct LocalTangentPlane {
    double lat0_deg = 0.0, lon0_deg = 0.0;
    double m_per_deg_north = 0.0, m_per_deg_east = 0.0;

    LocalTangentPlane() = default;
    LocalTangentPlane(double lat0, double lon0) : lat0_deg(lat0), lon0_deg(lon0) {
        const double a = 6378137.0, e2 = 6.69437999014e-3;
        const double phi = lat0 * M_PI / 180.0, s = std::sin(phi);
        const double w = std::sqrt(1.0 - e2 * s * s);
        const double M = a * (1.0 - e2) / (w * w * w); // meridional radius
        const double N = a / w;                        // prime vertical radius
        m_per_deg_north = M * M_PI / 180.0;
        m_per_deg_east = N * std::cos(phi) * M_PI / 180.0;
    }
    double east_m(double lon_deg) const {
        double d = lon_deg - lon0_deg;
        d -= 360.0 * std::round(d / 360.0); // across the antimeridian
        return d * m_per_deg_east;
    }
    double north_m(double lat_deg) const { return (lat_deg - lat0_deg) * m_per_deg_north; }
};

} // namespace undertow::currents
