#include "vehicle.hpp"

#include <cmath>
#include <sstream>

namespace undertow::mujoco_host {

std::string remus_mjcf(const std::vector<std::string> &names,
                       const std::vector<Eigen::Vector3d> &starts, const std::string &mesh_path,
                       const RemusParams &p, const FoldedInertia &f) {
    std::ostringstream x;
    x.precision(9);
    // Gravity on; buoyancy is applied by the host. No contacts: the vehicle
    // is alone in open water.
    x << "<mujoco model=\"remus100\">\n"
      << "  <option timestep=\"0.01\" gravity=\"0 0 -" << p.g << "\" integrator=\"RK4\"/>\n"
      << "  <compiler angle=\"radian\"/>\n"
      << "  <asset><mesh name=\"remus\" file=\"" << mesh_path << "\"/></asset>\n"
      << "  <worldbody>\n";
    for (size_t i = 0; i < names.size(); ++i) {
        const auto &s = starts[i];
        x << "    <body name=\"" << names[i] << "\" pos=\"" << s.x() << " " << s.y() << " " << s.z()
          << "\">\n"
          << "      <freejoint/>\n"
          << "      <inertial pos=\"" << p.cg.x() << " " << p.cg.y() << " " << p.cg.z()
          << "\" mass=\"" << p.mass + f.translational << "\" diaginertia=\""
          << p.inertia.x() + f.rotational.x() << " " << p.inertia.y() + f.rotational.y() << " "
          << p.inertia.z() + f.rotational.z() << "\"/>\n"
          << "      <geom type=\"mesh\" mesh=\"remus\" contype=\"0\" conaffinity=\"0\" "
             "mass=\"0\"/>\n"
          << "    </body>\n";
    }
    x << "  </worldbody>\n</mujoco>\n";
    return x.str();
}

std::array<double, 6> hydrodynamic_wrench(const BodyKinematics &k,
                                          const Eigen::Vector3d &current_world,
                                          const RemusParams &p, const FoldedInertia &f,
                                          double surge_acc) {
    const Eigen::Matrix3d R = k.orientation.toRotationMatrix(); // body -> world
    // Relative velocity in the body frame: the water moves, the body moves.
    const Eigen::Vector3d vr = k.velocity - R.transpose() * current_world;
    Eigen::Matrix<double, 6, 1> nu;
    nu << vr, k.angular;
    Eigen::Matrix<double, 6, 1> tau;
    for (int i = 0; i < 6; ++i) tau[i] = -(p.linear[i] + p.quadratic[i] * std::fabs(nu[i])) * nu[i];
    // Surge feels m + A11, not m + A22: push back the difference with the
    // last step's acceleration. The loop gain (A22 - A11)/(m + A22) is about
    // 0.5 for the REMUS, below 1, so the lag cannot run away.
    tau[0] += (f.translational - p.surge_added_mass) * surge_acc;
    const Eigen::Vector3d force = R * tau.head<3>();
    Eigen::Vector3d torque = R * tau.tail<3>();
    const Eigen::Vector3d buoyancy(0, 0, p.rho * p.g * p.volume); // at the CB, the body origin
    // MuJoCo weighs the folded added mass too; water has no weight in it, so
    // it is lifted back where MuJoCo puts it, at the centre of gravity.
    const Eigen::Vector3d unweigh(0, 0, f.translational * p.g);
    torque += (R * p.cg).cross(unweigh);
    const Eigen::Vector3d total = force + buoyancy + unweigh;
    return {total.x(), total.y(), total.z(), torque.x(), torque.y(), torque.z()};
}

} // namespace undertow::mujoco_host
