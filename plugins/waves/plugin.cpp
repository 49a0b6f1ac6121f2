// libundertow_waves.so: configuration to a wave model (strips on the
// vehicle's mesh, or a BEM database) and its time-domain tables, and the
// entry points. No physics here.
#include <algorithm>
#include <cmath>
#include <optional>

#include "sea/slow_drift_table.hpp"
#include "sea/wave_load_table.hpp"
#include "undertow/sdk/plugin.hpp"
#include "undertow/waves/database_model.hpp"
#include "undertow/waves/mean_wave_load.hpp"
#include "undertow/waves/validity.hpp"
#include "undertow/waves/waves_config.hpp"

namespace {

using namespace undertow::waves;

// The entry points over any wave model and its time-domain table; what each
// call checks beyond the model is the subclass's.
class TabulatedWaves : public undertow::Model {
  public:
    TabulatedWaves(WavesSetup setup, std::shared_ptr<const WaveModel> model,
                   const undertow::Logger &log)
        : setup_(std::move(setup)), model_(std::move(model)),
          table_(*model_, make_sea(setup_.sea), setup_.submergence, setup_.speed,
                 setup_.calibration, [&](size_t done, size_t total) {
                     if (total >= 16 && (done % (total / 8) == 0 || done == total))
                         log.info("waves: tabulated " + std::to_string(done) + " of " +
                                  std::to_string(total) + " sea components");
                 }) {
        if (setup_.second_order)
            drift_.emplace(*model_, table_.sea(), setup_.submergence, setup_.calibration,
                           [&](size_t done, size_t total) {
                               log.info("waves: second order: mean load at " +
                                        std::to_string(done) + " of " + std::to_string(total) +
                                        " frequencies");
                           });
    }

    env_status wave(double t, const env_body_state &b, double w[6]) const override {
        const double *q = b.orientation;
        const double yaw =
            std::atan2(2 * (q[0] * q[3] + q[1] * q[2]), 1 - 2 * (q[2] * q[2] + q[3] * q[3]));
        const Eigen::Vector3d p(b.position[0], b.position[1], b.position[2]);
        const auto out = setup_.first_order ? table_.wrench(t, p, yaw, b.linear_velocity[0])
                                            : std::array<double, 6>{};
        for (int j = 0; j < 6; ++j) w[j] = out[j];
        if (drift_) {
            const auto second = drift_->wrench(t, p, yaw);
            for (int j = 0; j < 6; ++j) w[j] += second[j];
        }
        return check_eval(-p.z());
    }

    env_status wave_kinematics(double t, std::span<const double> xyz, std::span<double> vel,
                               std::span<double> acc) const override {
        for (size_t i = 0; i < xyz.size() / 3; ++i)
            table_.kinematics(t, &xyz[3 * i], &vel[3 * i], &acc[3 * i]);
        return ENV_OK;
    }

    env_status wave_transfer(const env_wave_condition &c, double out[48]) const override {
        const WaveCondition wc{c.omega, c.heading, c.speed, c.submergence};
        const TransferTerms t = calibrated_transfer(*model_, setup_.calibration, wc);
        const ModeVector *terms[4] = {&t.froude_krylov, &t.diffraction, &t.fins, &t.total};
        for (int k = 0; k < 4; ++k)
            for (int j = 0; j < 6; ++j) {
                out[(k * 6 + j) * 2] = std::real((*terms[k])[j]);
                out[(k * 6 + j) * 2 + 1] = std::imag((*terms[k])[j]);
            }
        return check_condition(wc, t.k);
    }

    env_status wave_radiation(const env_wave_condition &c, double a[36],
                              double b[36]) const override {
        const WaveCondition wc{c.omega, c.heading, c.speed, c.submergence};
        const Radiation r = model_->radiation(water_frame(model_->water(), setup_.calibration, wc));
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
                a[6 * i + j] = r.added_mass(i, j);
                b[6 * i + j] = r.damping(i, j);
            }
        return check_condition(wc, 0.0);
    }

    env_status wave_impulse_response(double s, double dt, size_t n, double a[36],
                                     double *k) const override {
        const Matrix6d ainf = model_->added_mass_infinite(s);
        const auto kernel = model_->impulse_response(s, dt, n);
        for (int i = 0; i < 6; ++i)
            for (int j = 0; j < 6; ++j) {
                a[6 * i + j] = ainf(i, j);
                for (size_t m = 0; m < n; ++m) k[36 * m + 6 * i + j] = kernel[m](i, j);
            }
        WaveCondition wc;
        wc.omega = 0;
        wc.submergence = s;
        return check_condition(wc, 0.0);
    }

    env_status wave_mean_load(const env_wave_condition &c, double out[6]) const override {
        const WaveCondition wc{c.omega, c.heading, c.speed, c.submergence};
        const Vector6d m = model_->mean_load(c.omega, {c.heading}, c.submergence).front();
        for (int j = 0; j < 6; ++j) out[j] = m[j];
        return warn(mean_load_warnings(wc));
    }

  protected:
    // What the mean load of a condition leaves out, after it was computed (a
    // database refuses before: it has none).
    virtual std::vector<std::string> mean_load_warnings(const WaveCondition &) const { return {}; }
    // The body origin `submergence` m down, every sea component acting.
    virtual env_status check_eval(double submergence) const = 0;
    // One condition (ω 0: none in particular), waves up to wave number k.
    virtual env_status check_condition(const WaveCondition &c, double k) const = 0;

    // The encounter frequency's warnings for one condition (none for ω 0).
    std::vector<std::string> encounter(const WaveCondition &c) const {
        if (!(c.omega > 0)) return {};
        const Water &w = model_->water();
        return encounter_warnings(c.omega, wave_number(c.omega, w.depth, w.gravity), c.speed,
                                  c.heading);
    }

    static env_status warn(const std::vector<std::string> &w) {
        if (w.empty()) return ENV_OK;
        undertow::report(join_warnings(w));
        return ENV_WARNING;
    }

    WavesSetup setup_;
    std::shared_ptr<const WaveModel> model_;
    WaveLoadTable table_;
    std::optional<SlowDriftTable> drift_; // "second_order": true
};

// Strip theory: where it stops holding (validity.hpp).
class StripWaves final : public TabulatedWaves {
  public:
    // The model shares ownership of the whole body (mesh, solid, sections).
    StripWaves(WavesSetup setup, const std::shared_ptr<VehicleBody> &body,
               const undertow::Logger &log)
        : TabulatedWaves(std::move(setup),
                         std::shared_ptr<const WaveModel>(body, body->model.get()), log),
          strips_(static_cast<const StripModel &>(*model_)),
          standing_(body_warnings(strips_, setup_.limits)) {
        for (auto &w : coefficient_warnings(strips_, setup_.options.deep_free_surface))
            standing_.push_back(std::move(w));
        // The depth checks at eval time are plain comparisons; the words
        // are made only when a check fails.
        r_ = strips_.max_section_radius();
        kr_warning_ = table_.max_k() * r_ > setup_.limits.kr_max;
    }

  private:
    env_status check_eval(double submergence) const override {
        return check(submergence, table_.max_k(), {}, setup_.submergence);
    }
    env_status check_condition(const WaveCondition &c, double k) const override {
        return check(c.submergence, k, encounter(c));
    }
    std::vector<std::string> mean_load_warnings(const WaveCondition &c) const override {
        return undertow::waves::mean_load_warnings(strips_.mean_wave_load(c.submergence)->report(),
                                                   strips_.water(), c.speed);
    }
    // `tabulated_at`: the depth of the loads when they are the table's.
    env_status check(double submergence, double k, std::vector<std::string> extra,
                     double tabulated_at = NAN) const {
        const auto &m = strips_;
        const auto &l = setup_.limits;
        const double top = submergence - m.z_max();
        const double h = m.water().depth;
        const bool depth_ok =
            top >= l.clearance_radii * r_ &&
            (!std::isfinite(h) || h - submergence + m.z_min() >= l.clearance_radii * r_);
        if (standing_.empty() && extra.empty() && depth_ok && k * r_ <= l.kr_max &&
            !(k == table_.max_k() && kr_warning_))
            return ENV_OK;
        std::vector<std::string> w = standing_;
        for (auto &x : condition_warnings(m, l, submergence, k, tabulated_at))
            w.push_back(std::move(x));
        for (auto &x : extra) w.push_back(std::move(x));
        return warn(w);
    }

    const StripModel &strips_;
    std::vector<std::string> standing_;
    double r_ = 0;
    bool kr_warning_ = false;
};

// A BEM database: where a call leaves its table (database_model.hpp).
class DatabaseWaves final : public TabulatedWaves {
  public:
    DatabaseWaves(WavesSetup setup, std::shared_ptr<const DatabaseModel> db,
                  const undertow::Logger &log)
        : TabulatedWaves(std::move(setup), db, log), db_(*db) {
        // The sea's components against the table, once: a body's yaw and
        // depth change at every step, its sea does not.
        for (const auto &c : table_.sea()) {
            WaveCondition wc{c.omega, c.direction, setup_.speed, setup_.submergence};
            for (auto &w : db_.condition_warnings(wc))
                if (std::find(standing_.begin(), standing_.end(), w) == standing_.end() &&
                    w.find("heading") == std::string::npos)
                    standing_.push_back(std::move(w));
        }
        if (!db_.covers_every_heading())
            standing_.push_back("database: its headings do not cover the circle, and the body's "
                                "yaw turns the waves: loads outside are held at the nearest");
    }

  private:
    env_status check_eval(double submergence) const override {
        const double d = db_.database().submergence;
        if (standing_.empty() && std::fabs(submergence - d) <= kDepthSlack * d) return ENV_OK;
        std::vector<std::string> w = standing_;
        if (std::fabs(submergence - d) > kDepthSlack * d)
            w.push_back("database: computed " + std::to_string(d) + " m down, the body is " +
                        std::to_string(submergence) +
                        " m down: the exciting load follows the wave's decay, the coefficients "
                        "do not");
        return warn(w);
    }
    env_status check_condition(const WaveCondition &c, double) const override {
        if (c.omega == 0) return ENV_OK;
        std::vector<std::string> w = db_.condition_warnings(c);
        for (auto &x : encounter(c)) w.push_back(std::move(x));
        return warn(w);
    }

    // A body moving about its nominal depth by under a tenth of it is where
    // the database was computed.
    static constexpr double kDepthSlack = 0.1;
    const DatabaseModel &db_;
    std::vector<std::string> standing_;
};

std::unique_ptr<undertow::Model> make_waves(const undertow::Config &config,
                                            const undertow::Logger &log) {
    WavesSetup setup = read_waves_config(config);
    if (setup.use_database) {
        auto db = std::make_shared<const DatabaseModel>(load_database(setup));
        log.info("waves: database " + db->database().source + ", " +
                 std::to_string(db->database().omega.size()) + " frequencies x " +
                 std::to_string(db->database().heading.size()) + " headings");
        for (const auto &n : db->notes()) log.info("waves: " + n);
        return std::make_unique<DatabaseWaves>(std::move(setup), std::move(db), log);
    }
    VehicleBody body = build_vehicle(setup);
    for (const auto &m : body.messages) log.info(m);
    return std::make_unique<StripWaves>(std::move(setup),
                                        std::make_shared<VehicleBody>(std::move(body)), log);
}

} // namespace

UNDERTOW_PLUGIN(
    make_waves, "undertow.waves", "0.1.0",
    "wave loads by strip theory on sections cut from the vehicle's mesh, or from a BEM database",
    ENV_CAP_WAVES | ENV_CAP_WAVE_KINEMATICS | ENV_CAP_WAVE_TRANSFER | ENV_CAP_WAVE_MEAN_LOAD)
