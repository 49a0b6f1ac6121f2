// A constituent's current ellipse from the cosine and sine coefficients of
// its two velocity components, and the ellipse's 95 % intervals from their
// covariance, linearised. The conventions are UTide's (Codiga 2011) and
// T_TIDE's, so that a table can be read beside theirs:
//   u = Xu cos(a) + Yu sin(a),  v = Xv cos(a) + Yv sin(a),
// a the constituent's argument (V + u with an epoch, else ω t);
//   major    semi-major axis, m/s (>= 0)
//   minor    semi-minor axis, m/s; negative when the vector turns clockwise
//   inclination_deg  the major axis, counter-clockwise from east, [0, 180)
//   phase_deg        the lag g of the velocity's maximum along the major
//                    axis behind a, [0, 360): the major-axis component is
//                    major·cos(a − g)
#pragma once

#include <Eigen/Core>

namespace undertow::currents {

struct Ellipse {
    double major = 0, minor = 0, inclination_deg = 0, phase_deg = 0;
};

// Coefficients in the order Xu, Yu, Xv, Yv.
Ellipse ellipse_of(const Eigen::Vector4d &coefficients);

// The 95 % half-widths (1.96 standard deviations) of each ellipse parameter
// from the full covariance of the four coefficients, by the first-order
// (delta) method. UTide's linearised method takes the coefficients as
// uncorrelated; with the full covariance the two agree where the fit's
// columns are near orthogonal, as on a record of many cycles. The angles'
// widths grow without bound as the ellipse turns circular (inclination) or
// its speed vanishes (phase): they are then not defined and say so by size.
Ellipse half_widths_95(const Eigen::Vector4d &coefficients, const Eigen::Matrix4d &covariance);

} // namespace undertow::currents
