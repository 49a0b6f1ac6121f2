// libundertow_waves.so: configuration to a strip model and its time-domain
// tables, and the entry points. No physics here.
#include <cmath>

#include "sea/wave_load_table.hpp"
#include "undertow/sdk/plugin.hpp"
#include "undertow/waves/validity.hpp"
#include "undertow/waves/waves_config.hpp"

namespace {

using namespace undertow::waves;

class WavesModel final : public undertow::Model {
  public:
    WavesModel(WavesSetup setup, VehicleBody body, const undertow::Logger &log)
        : setup_(std::move(setup)), body_(std::move(body)),
          table_(*body_.model, make_sea(setup_.sea), setup_.submergence, setup_.speed,
                 setup_.calibration,
                 [&](size_t done, size_t total) {
                     if (total >= 16 && (done % (total / 8) == 0 || done == total))
                         log.info("waves: tabulated " + std::to_string(done) + " of " +
                                  std::to_string(total) + " sea components");
                 }),
          standing_(body_warnings(*body_.model, setup_.limits)) {
        for (auto &w : coefficient_warnings(*body_.model, setup_.options.deep_free_surface))
            standing_.push_back(std::move(w));
        const auto &m = *body_.model;
        // The depth checks at eval time are plain comparisons; the words
        // are made only when a check fails.
        r_ = m.max_section_radius();
        kr_warning_ = table_.max_k() * r_ > setup_.limits.kr_max;
    }

    env_status wave(double t, const env_body_state &b, double w[6]) const override {
        const double *q = b.orientation;
        const double yaw =
            std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
        const Eigen::Vector3d p(b.position[0], b.position[1], b.position[2]);
        const auto out = table_.wrench(t, p, yaw, b.linear_velocity[0]);
        for (int j = 0; j < 6; ++j) w[j] = out[j];
        return warn_if_needed(-p.z(), table_.max_k());
    }

    env_status wave_kinematics(double t, std::span<const double> xyz, std::span<double> vel,
                               std::span<double> acc) const override {
        for (size_t i = 0; i < xyz.size() / 3; ++i)
            table_.kinematics(t, &xyz[3 * i], &vel[3 * i], &acc[3 * i]);
        return ENV_OK;
    }

    env_status wave_transfer(const env_wave_condition &c, double out[48]) const override {
        const TransferTerms t = calibrated_transfer(*body_.model, setup_.calibration,
                                                    {c.omega, c.heading, c.speed, c.submergence});
        const ModeVector *terms[4] = {&t.froude_krylov, &t.diffraction, &t.fins, &t.total};
        for (int k = 0; k < 4; ++k)
            for (int j = 0; j < 6; ++j) {
                out[(k * 6 + j) * 2] = std::real((*terms[k])[j]);
                out[(k * 6 + j) * 2 + 1] = std::imag((*terms[k])[j]);
            }
        return warn_if_needed(c.submergence, t.k);
    }

    env_status wave_radiation(const env_wave_condition &c, double a[36],
                              double b[36]) const override {
        const Radiation r =
            body_.model->radiation(water_frame(body_.model->water(), setup_.calibration,
                                               {c.omega, c.heading, c.speed, c.submergence}));
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
                a[6 * i + j] = r.added_mass(i, j);
                b[6 * i + j] = r.damping(i, j);
            }
        return warn_if_needed(c.submergence, 0.0);
    }

    env_status wave_impulse_response(double s, double dt, size_t n, double a[36],
                                     double *k) const override {
        const Matrix6d ainf = body_.model->added_mass_infinite();
        const auto kernel = body_.model->impulse_response(s, dt, n);
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
                a[6 * i + j] = ainf(i, j);
                for (size_t m = 0; m < n; ++m) k[36 * m + 6 * i + j] = kernel[m](i, j);
            }
        return warn_if_needed(s, 0.0);
    }

  private:
    env_status warn_if_needed(double submergence, double k) const {
        const auto &m = *body_.model;
        const auto &l = setup_.limits;
        const double top = submergence - m.z_max();
        const double h = m.water().depth;
        const bool depth_ok =
            top >= l.clearance_radii * r_ &&
            (!std::isfinite(h) || h - submergence + m.z_min() >= l.clearance_radii * r_);
        if (standing_.empty() && depth_ok && k * r_ <= l.kr_max &&
            !(k == table_.max_k() && kr_warning_))
            return ENV_OK;
        std::vector<std::string> w = standing_;
        for (auto &x : condition_warnings(m, l, submergence, k)) w.push_back(std::move(x));
        if (w.empty()) return ENV_OK;
        undertow::report(join_warnings(w));
        return ENV_WARNING;
    }

    WavesSetup setup_;
    VehicleBody body_;
    WaveLoadTable table_;
    std::vector<std::string> standing_;
    double r_ = 0;
    bool kr_warning_ = false;
};

std::unique_ptr<undertow::Model> make_waves(const undertow::Config &config,
                                            const undertow::Logger &log) {
    WavesSetup setup = read_waves_config(config);
    VehicleBody body = build_vehicle(setup);
    for (const auto &m : body.messages) log.info(m);
    auto model = std::make_unique<WavesModel>(std::move(setup), std::move(body), log);
    return model;
}

} // namespace

UNDERTOW_PLUGIN(make_waves, "undertow.waves", "0.1.0",
                "wave loads by strip theory on sections cut from the vehicle's mesh",
                ENV_CAP_WAVES | ENV_CAP_WAVE_KINEMATICS | ENV_CAP_WAVE_TRANSFER)
