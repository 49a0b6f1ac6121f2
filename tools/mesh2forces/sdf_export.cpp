#include "sdf_export.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace undertow::mesh2forces {

namespace {

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", v == 0.0 ? 0.0 : v); // no "-0"
    return buf;
}

// What a Fossen-style block cannot hold: the largest coupling left out,
// relative to the diagonal entries it couples.
std::string dropped_couplings(const Eigen::Matrix<double, 6, 6> &m, const char *what) {
    const char *modes[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};
    double worst = 0;
    int wi = 0, wj = 0;
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) {
            if (i == j) continue;
            const double scale = std::sqrt(std::fabs(m(i, i) * m(j, j)));
            if (scale > 0 && std::fabs(m(i, j)) / scale > worst)
                worst = std::fabs(m(i, j)) / scale, wi = i, wj = j;
        }
    std::ostringstream o;
    o << "diagonal " << what << " only; the largest coupling left out is " << modes[wi] << "-"
      << modes[wj] << ", " << num(m(wi, wj)) << " (" << num(worst)
      << " of the geometric mean of its diagonal entries)";
    return o.str();
}

std::string where(const HydrodynamicCoefficients &c) {
    std::ostringstream o;
    if (std::isinf(c.omega_rad_s))
        o << "the infinite-frequency added mass A(inf); radiation damping is zero there";
    else
        o << "omega " << num(c.omega_rad_s) << " rad/s, " << num(c.submergence_m)
          << " m down: A(omega) and the wave radiation damping B(omega)";
    return o.str();
}

std::string gz_block(const HydrodynamicCoefficients &c) {
    // Fossen's hydrodynamic derivatives (Guidance and Control of Ocean
    // Vehicles, 1994): X_udot = -A11, ..., X_u = -B11; negative for a body
    // that resists, as in the system's own example vehicle (tethys).
    const char *added[6] = {"xDotU", "yDotV", "zDotW", "kDotP", "mDotQ", "nDotR"};
    const char *lin[6] = {"xU", "yV", "zW", "kP", "mQ", "nR"};
    const char *quad[6] = {"xUU", "yVV", "zWW", "kPP", "mQQ", "nRR"};
    std::ostringstream o;
    o << "    <plugin filename=\"ignition-gazebo-hydrodynamics-system\"\n"
      << "            name=\"ignition::gazebo::systems::Hydrodynamics\">\n"
      << "      <!-- Undertow " << c.source << ": " << where(c) << ". Fossen's derivatives:\n"
      << "           xDotU = -A11 ... nDotR = -A66, xU = -B11 ... nR = -B66. "
      << dropped_couplings(c.added_mass, "added mass") << ".\n"
      << "           Quadratic (viscous) damping is not a potential-flow result: 0 here, "
         "yours to set. -->\n"
      << "      <link_name>" << c.link_name << "</link_name>\n"
      << "      <water_density>" << num(c.density_kg_m3) << "</water_density>\n";
    for (int i = 0; i < 6; ++i)
        o << "      <" << added[i] << ">" << num(-c.added_mass(i, i)) << "</" << added[i] << ">\n";
    for (int i = 0; i < 6; ++i)
        o << "      <" << lin[i] << ">" << num(-c.damping(i, i)) << "</" << lin[i] << ">\n";
    for (int i = 0; i < 6; ++i) o << "      <" << quad[i] << ">0</" << quad[i] << ">\n";
    o << "    </plugin>\n";
    return o.str();
}

std::string uuv_block(const HydrodynamicCoefficients &c) {
    // UUV Simulator's HMFossen reads the added mass as the positive matrix
    // M_A (6 x 6, row-major, about the body origin) and the damping as
    // Fossen's derivatives (negative), as its RexROV example gives them.
    std::ostringstream o;
    o << "    <plugin name=\"uuv_plugin\" filename=\"libuuv_underwater_object_ros_plugin.so\">\n"
      << "      <!-- Undertow " << c.source << ": " << where(c) << ". added_mass = A (6 x 6, "
      << "row-major, body frame about its origin), linear_damping = -diag(B).\n"
      << "           Quadratic (viscous) damping is not a potential-flow result: 0 here, "
         "yours to set. -->\n"
      << "      <fluid_density>" << num(c.density_kg_m3) << "</fluid_density>\n"
      << "      <link name=\"" << c.link_name << "\">\n"
      << "        <neutrally_buoyant>0</neutrally_buoyant>\n"
      << "        <volume>" << num(c.volume_m3) << "</volume>\n"
      << "        <center_of_buoyancy>" << num(c.centre_of_buoyancy.x()) << " "
      << num(c.centre_of_buoyancy.y()) << " " << num(c.centre_of_buoyancy.z())
      << "</center_of_buoyancy>\n"
      << "        <hydrodynamic_model>\n"
      << "          <type>fossen</type>\n"
      << "          <added_mass>";
    for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) o << (i || j ? " " : "") << num(c.added_mass(i, j));
    o << "</added_mass>\n          <linear_damping>";
    for (int i = 0; i < 6; ++i) o << (i ? " " : "") << num(-c.damping(i, i));
    o << "</linear_damping>\n          <quadratic_damping>0 0 0 0 0 0</quadratic_damping>\n"
      << "        </hydrodynamic_model>\n"
      << "      </link>\n"
      << "    </plugin>\n";
    return o.str();
}

} // namespace

std::string hydrodynamics_sdf(const std::string &format, const HydrodynamicCoefficients &c) {
    std::string block;
    if (format == "gz-hydrodynamics")
        block = gz_block(c);
    else if (format == "uuv-fossen")
        block = uuv_block(c);
    else
        throw std::invalid_argument("--export takes gz-hydrodynamics or uuv-fossen, not " + format);
    std::ostringstream o;
    o << "<?xml version=\"1.0\"?>\n"
      << "<!-- Written by mesh2forces --export " << format
      << ". The <plugin> element is what a vehicle's model takes; the model around it only\n"
      << "     makes the file load as it is. Frames: body x forward, y left, z up (FLU), about "
         "the body origin. -->\n"
      << "<sdf version=\"1.9\">\n"
      << "  <model name=\"" << c.model_name << "\">\n"
      << "    <link name=\"" << c.link_name << "\"/>\n"
      << block << "  </model>\n</sdf>\n";
    return o.str();
}

} // namespace undertow::mesh2forces
