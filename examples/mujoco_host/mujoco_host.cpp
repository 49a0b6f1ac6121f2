#include "mujoco_host.hpp"

#include <cstring>
#include <fstream>
#include <stdexcept>

namespace undertow::mujoco_host {

namespace {

undertow_env *open_env(const std::string &plugin, const std::string &config) {
    undertow_env *e = nullptr;
    if (undertow_env_open(plugin.c_str(), config.c_str(), nullptr, &e) != ENV_OK)
        throw std::runtime_error(plugin + ": " + undertow_last_error(nullptr));
    return e;
}

} // namespace

MujocoHost::MujocoHost(const HostOptions &o) {
    if (!o.currents_plugin.empty()) currents_ = open_env(o.currents_plugin, o.currents_config);
    if (!o.waves_config.empty()) waves_ = open_env("waves", o.waves_config);
    if (o.radiation) {
        if (!waves_) throw std::runtime_error("radiation needs a wave model");
        // A(∞) from the strip model; MuJoCo's one mass takes the heave
        // (= sway) value, the rotations their own.
        std::vector<double> kernel(36 * 2000);
        double ainf[36];
        const env_status st = undertow_env_wave_impulse_response(
            waves_, o.submergence_for_radiation, 0.01, 2000, ainf, kernel.data());
        if (st >= ENV_ERROR)
            throw std::runtime_error(std::string("radiation: ") + undertow_last_error(waves_));
        f_.translational = ainf[6 * 2 + 2];
        f_.rotational = Eigen::Vector3d(ainf[6 * 3 + 3], ainf[6 * 4 + 4], ainf[6 * 5 + 5]);
        if (o.radiation_convolution) {
            for (size_t i = 0; i < o.starts.size(); ++i) memory_.emplace_back(kernel, 0.01);
        } else {
            if (undertow_radiation_fit(waves_, o.submergence_for_radiation, 0.01, 0.02,
                                       &radiation_) >= ENV_ERROR)
                throw std::runtime_error(std::string("radiation: ") +
                                         undertow_radiation_last_error(nullptr));
            undertow_radiation_report r{};
            r.struct_size = sizeof r;
            undertow_radiation_get_report(radiation_, &r);
            radiation_state_.assign(r.state_size * o.starts.size(), 0.0);
        }
    }
    std::vector<std::string> names;
    for (size_t i = 0; i < o.starts.size(); ++i) names.push_back("remus" + std::to_string(i));
    const std::string xml = remus_mjcf(names, o.starts, o.mesh_path, p_, f_);
    {
        std::ofstream out(o.mjcf_out);
        out << xml;
        if (!out) throw std::runtime_error("cannot write " + o.mjcf_out);
    }
    char error[1000] = "";
    m_ = mj_loadXML(o.mjcf_out.c_str(), nullptr, error, sizeof error);
    if (!m_) throw std::runtime_error("MuJoCo: " + std::string(error));
    d_ = mj_makeData(m_);
    for (const auto &n : names) bodies_.push_back(mj_name2id(m_, mjOBJ_BODY, n.c_str()));
    current_.assign(names.size(), Eigen::Vector3d::Zero());
    last_surge_.assign(names.size(), 0.0);
    surge_acc_.assign(names.size(), 0.0);
    xyz_.resize(3 * names.size());
    uvw_.resize(3 * names.size());
    mj_forward(m_, d_);
}

MujocoHost::~MujocoHost() {
    if (d_) mj_deleteData(d_);
    if (m_) mj_deleteModel(m_);
    undertow_radiation_destroy(radiation_);
    undertow_env_destroy(currents_);
    undertow_env_destroy(waves_);
}

BodyKinematics MujocoHost::kinematics(size_t i) const {
    // A free joint: qpos = position, quaternion (w x y z); qvel = linear
    // velocity in the world, angular velocity in the body frame.
    const int jnt = m_->body_jntadr[bodies_[i]];
    const mjtNum *q = d_->qpos + m_->jnt_qposadr[jnt];
    const mjtNum *v = d_->qvel + m_->jnt_dofadr[jnt];
    BodyKinematics k;
    k.position = Eigen::Vector3d(q[0], q[1], q[2]);
    k.orientation = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized();
    k.velocity = k.orientation.toRotationMatrix().transpose() * Eigen::Vector3d(v[0], v[1], v[2]);
    k.angular = Eigen::Vector3d(v[3], v[4], v[5]);
    return k;
}

std::vector<Eigen::Vector3d> MujocoHost::current(double t,
                                                 const std::vector<Eigen::Vector3d> &pts) const {
    std::vector<Eigen::Vector3d> out(pts.size(), Eigen::Vector3d::Zero());
    if (!currents_ || pts.empty()) return out;
    std::vector<double> xyz(3 * pts.size()), uvw(3 * pts.size());
    for (size_t i = 0; i < pts.size(); ++i)
        for (int k = 0; k < 3; ++k) xyz[3 * i + k] = pts[i][k];
    if (undertow_env_current_eval(currents_, t, pts.size(), xyz.data(), uvw.data()) >= ENV_ERROR)
        throw std::runtime_error(std::string("current: ") + undertow_last_error(currents_));
    for (size_t i = 0; i < pts.size(); ++i)
        out[i] = Eigen::Vector3d(uvw[3 * i], uvw[3 * i + 1], uvw[3 * i + 2]);
    return out;
}

void MujocoHost::step(const ExtraLoad &extra) {
    const size_t n = bodies_.size();
    std::vector<BodyKinematics> k(n);
    for (size_t i = 0; i < n; ++i) {
        k[i] = kinematics(i);
        for (int c = 0; c < 3; ++c) xyz_[3 * i + c] = k[i].position[c];
    }
    // One call for every vehicle: the plugin batches what a loop of single
    // calls would repeat.
    if (currents_) {
        if (undertow_env_current_eval(currents_, d_->time, n, xyz_.data(), uvw_.data()) >=
            ENV_ERROR)
            throw std::runtime_error(std::string("current: ") + undertow_last_error(currents_));
        for (size_t i = 0; i < n; ++i)
            current_[i] = Eigen::Vector3d(uvw_[3 * i], uvw_[3 * i + 1], uvw_[3 * i + 2]);
    }
    for (size_t i = 0; i < n; ++i) {
        std::array<double, 6> w = hydrodynamic_wrench(k[i], current_[i], p_, f_, surge_acc_[i]);
        const Eigen::Matrix3d R = k[i].orientation.toRotationMatrix();
        if (waves_) {
            env_body_state b{};
            b.struct_size = sizeof b;
            for (int c = 0; c < 3; ++c) {
                b.position[c] = k[i].position[c];
                b.linear_velocity[c] = k[i].velocity[c];
                b.angular_velocity[c] = k[i].angular[c];
            }
            const Eigen::Quaterniond &q = k[i].orientation;
            b.orientation[0] = q.w(), b.orientation[1] = q.x(), b.orientation[2] = q.y(),
            b.orientation[3] = q.z();
            double ww[6];
            if (undertow_env_wave_eval(waves_, d_->time, &b, ww) >= ENV_ERROR)
                throw std::runtime_error(std::string("waves: ") + undertow_last_error(waves_));
            // The wrench is the linear load on the level body at its heading
            // (env.h): it turns with the yaw only. Turning it with the pitch
            // too would make a mean force of second order, surge load times
            // pitch, that linear theory does not contain: with the body
            // pitching in phase with the surge load in head seas it pulled
            // the moored vehicle down by half a metre a minute.
            const double yaw = std::atan2(2 * (q.w() * q.z() + q.x() * q.y()),
                                          1 - 2 * (q.y() * q.y() + q.z() * q.z()));
            const Eigen::Matrix3d Rz = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix();
            const Eigen::Vector3d f = Rz * Eigen::Vector3d(ww[0], ww[1], ww[2]);
            const Eigen::Vector3d m = Rz * Eigen::Vector3d(ww[3], ww[4], ww[5]);
            for (int c = 0; c < 3; ++c) w[c] += f[c], w[3 + c] += m[c];
        }
        if (!memory_.empty() || radiation_) {
            const std::array<double, 6> nu{k[i].velocity.x(), k[i].velocity.y(), k[i].velocity.z(),
                                           k[i].angular.x(),  k[i].angular.y(),  k[i].angular.z()};
            std::array<double, 6> mem{};
            if (radiation_) {
                const size_t per = radiation_state_.size() / bodies_.size();
                if (undertow_radiation_step(radiation_, 1, nu.data(), &radiation_state_[per * i],
                                            mem.data()) >= ENV_ERROR)
                    mem = {};
            } else {
                mem = memory_[i].push(nu);
            }
            const Eigen::Vector3d f = R * Eigen::Vector3d(mem[0], mem[1], mem[2]);
            const Eigen::Vector3d m = R * Eigen::Vector3d(mem[3], mem[4], mem[5]);
            for (int c = 0; c < 3; ++c) w[c] += f[c], w[3 + c] += m[c];
        }
        if (extra) {
            const auto e = extra(i, k[i]);
            for (int c = 0; c < 6; ++c) w[c] += e[c];
        }
        // xfrc_applied acts at the centre of mass: move the moment there.
        const int b = bodies_[i];
        const Eigen::Vector3d com(d_->xipos[3 * b], d_->xipos[3 * b + 1], d_->xipos[3 * b + 2]);
        const Eigen::Vector3d F(w[0], w[1], w[2]);
        const Eigen::Vector3d M =
            Eigen::Vector3d(w[3], w[4], w[5]) + (k[i].position - com).cross(F);
        for (int c = 0; c < 3; ++c) {
            d_->xfrc_applied[6 * b + c] = F[c];
            d_->xfrc_applied[6 * b + 3 + c] = M[c];
        }
    }
    mj_step(m_, d_);
    for (size_t i = 0; i < n; ++i) {
        const double u = kinematics(i).velocity.x();
        surge_acc_[i] = (u - last_surge_[i]) / m_->opt.timestep;
        last_surge_[i] = u;
    }
}

} // namespace undertow::mujoco_host
