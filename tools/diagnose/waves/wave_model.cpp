#include "waves/wave_model.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <numbers>
#include <thread>
#include <tuple>

#include "common/model_instance.hpp"
#include "undertow/loader.h"
#include "undertow/sdk/error.hpp"
#include "undertow/waves/calibration.hpp"
#include "undertow/waves/linear_wave.hpp"
#include "undertow/waves/waves_config.hpp"

namespace undertow::diagnose {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The distinct conditions, a row of each (the first met), and the condition
// of every row.
void group(const WaveRecord &rec, std::vector<size_t> &of,
           std::vector<const WaveMeasurement *> &c) {
    c.assign(number_conditions(rec, of), nullptr);
    for (size_t r = 0; r < rec.rows.size(); ++r)
        if (!c[of[r]]) c[of[r]] = &rec.rows[r];
}

std::unique_ptr<ModelInstance> open_waves(const nlohmann::json &config) {
    return std::make_unique<ModelInstance>("waves", config.dump());
}

// Runs f(i) for i in [0, n) on `threads` threads (0: the machine's, at
// most 2); each i writes only its own results, so the answer does not depend
// on the thread count.
template <class F> void parallel_for(size_t n, size_t threads, F f) {
    if (threads == 0)
        threads = std::min<size_t>(2, std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::exception_ptr> err(threads);
    std::vector<std::thread> pool;
    for (size_t w = 0; w < threads; ++w)
        pool.emplace_back([&, w] {
            try {
                for (size_t i = w; i < n; i += threads) f(i);
            } catch (...) {
                err[w] = std::current_exception();
            }
        });
    for (auto &t : pool) t.join();
    for (auto &e : err)
        if (e) std::rethrow_exception(e);
}

// env_wave_transfer at a condition; an error names the frequency. Returns
// ENV_OK or ENV_WARNING.
env_status transfer(undertow_env *e, double omega, double heading, double speed, double submergence,
                    double out[48]) {
    const env_wave_condition c{sizeof(env_wave_condition), 0, omega, heading, speed, submergence};
    const env_status s = undertow_env_wave_transfer(e, &c, out);
    if (s >= ENV_ERROR)
        throw Error(ENV_ERROR, "model waves at " + std::to_string(omega) +
                                   " rad/s: " + undertow_last_error(e));
    return s;
}

cplx term(const double *out, int t, int mode) {
    return {out[(t * 6 + mode) * 2], out[(t * 6 + mode) * 2 + 1]};
}

// The parameters that act on the condition and on the reported load, as the
// plugin's calibration block.
waves::Calibration calibration_of(const WaveParameters &p) {
    waves::Calibration c;
    c.sensor_delay = p.sensor_delay;
    c.amplitude_scale = p.amplitude_scale;
    c.heading_offset = p.heading_offset;
    c.current_along_waves = p.current;
    for (size_t j = 0; j < 6; ++j)
        c.channel_gain[j] = std::abs(p.channel[j]), c.channel_phase[j] = std::arg(p.channel[j]);
    return c;
}

} // namespace

// The plugin's own reader gives the defaults, ranges and messages.
WaveParameters wave_parameters_of(const nlohmann::json &config) {
    const waves::WavesSetup s = waves::read_waves_config(
        Config::from_json(config.is_object() ? config : nlohmann::json::object()));
    const waves::StripOptions &o = s.options;
    WaveParameters p;
    p.froude_krylov = o.froude_krylov ? 1 : 0;
    p.added_mass = o.diffraction ? o.added_mass_scale : 0;
    p.wave_damping = o.diffraction ? o.wave_damping_scale : 0;
    p.fin_lift = o.fins ? o.fin_lift_scale : 0;
    p.sensor_delay = s.calibration.sensor_delay;
    p.amplitude_scale = s.calibration.amplitude_scale;
    p.heading_offset = s.calibration.heading_offset;
    p.current = s.calibration.current_along_waves;
    for (int j = 0; j < 6; ++j) p.channel[static_cast<size_t>(j)] = s.calibration.channel_factor(j);
    p.corrections_3d = o.corrections_3d ? 1 : 0;
    return p;
}

nlohmann::json wave_config_with(const nlohmann::json &config, const WaveParameters &p) {
    nlohmann::json c = config.is_object() ? config : nlohmann::json::object();
    auto &terms = c["terms"];
    auto &cal = c["calibration"];
    const bool diffraction = p.added_mass > 0 || p.wave_damping > 0;
    terms["froude_krylov"] = p.froude_krylov > 0;
    terms["diffraction"] = diffraction;
    terms["fins"] = p.fin_lift > 0;
    if (diffraction) {
        cal["added_mass_scale"] = p.added_mass;
        cal["wave_damping_scale"] = p.wave_damping;
    }
    if (p.fin_lift > 0) cal["fin_lift_scale"] = p.fin_lift;
    if (p.corrections_3d > 0) c["corrections"] = "3d";
    auto set = [&](const char *key, double v, double neutral) {
        if (v != neutral || cal.contains(key)) cal[key] = v;
    };
    set("sensor_delay_s", p.sensor_delay, 0);
    set("wave_amplitude_scale", p.amplitude_scale, 1);
    set("heading_offset_deg", p.heading_offset / kDeg, 0);
    set("current_along_waves_m_s", p.current, 0);
    bool channels = cal.contains("channel_gain") || cal.contains("channel_phase_deg");
    for (const cplx &f : p.channel) channels = channels || f != cplx(1, 0);
    if (channels) {
        std::vector<double> gain, phase;
        for (const cplx &f : p.channel)
            gain.push_back(std::abs(f)), phase.push_back(std::arg(f) / kDeg);
        cal["channel_gain"] = gain;
        cal["channel_phase_deg"] = phase;
    }
    if (cal.empty()) c.erase("calibration");
    return c;
}

nlohmann::json with_depth(nlohmann::json c, double depth) {
    if (!c.is_object()) c = nlohmann::json::object();
    if (std::isfinite(depth))
        c["water"]["depth_m"] = depth;
    else if (c.contains("water") && c["water"].is_object())
        c["water"].erase("depth_m");
    return c;
}

struct WaveLoadPredictor::Instances {
    // Per water depth: the added mass alone, and the wave damping alone, in
    // the diffraction term; every other term on and neutral. With strips
    // alone, the same two with the 3-D corrections.
    struct Pair {
        std::unique_ptr<ModelInstance> added_mass, damping;
    };
    std::map<double, Pair> by_depth, by_depth_3d;
};

WaveLoadPredictor::WaveLoadPredictor(const nlohmann::json &baseline, const WaveRecord &rec,
                                     size_t threads)
    : env_(std::make_unique<Instances>()), rec_(rec), threads_(threads) {
    group(rec, condition_of_, cond_);
    nlohmann::json base = baseline.is_object() ? baseline : nlohmann::json::object();
    // The baseline as the plugin reads it: its gravity for the dispersion,
    // and whether it is strips alone.
    const waves::WavesSetup setup = waves::read_waves_config(Config::from_json(base));
    gravity_ = setup.water.gravity;
    const bool strips_alone = !setup.use_database && !setup.options.corrections_3d;
    base.erase("calibration");
    // The tables of the time domain are not used here: a regular sea is
    // the cheapest to build.
    base["sea"] = {{"spectrum", "regular"}, {"omega_rad_s", 1.0}, {"amplitude_m", 1.0}};
    base["terms"]["froude_krylov"] = true;
    base["terms"]["diffraction"] = true;
    base["terms"]["fins"] = true;
    for (const WaveMeasurement *m : cond_) {
        if (env_->by_depth.count(m->depth)) continue;
        nlohmann::json a = with_depth(base, m->depth), b = a;
        a["calibration"] = {{"wave_damping_scale", 0.0}};
        b["calibration"] = {{"added_mass_scale", 0.0}};
        env_->by_depth[m->depth] = {open_waves(a), open_waves(b)};
        if (!strips_alone) continue;
        a["corrections"] = b["corrections"] = "3d";
        env_->by_depth_3d[m->depth] = {open_waves(a), open_waves(b)};
    }
}

bool WaveLoadPredictor::can_correct_3d() const { return !env_->by_depth_3d.empty(); }

nlohmann::json WaveLoadPredictor::corrections_3d_solution() const {
    if (!can_correct_3d()) return nlohmann::json::object();
    std::vector<double> omegas;
    const WaveMeasurement *deepest = cond_.front();
    for (const WaveMeasurement *m : cond_) {
        omegas.push_back(m->omega);
        if (m->submergence > deepest->submergence) deepest = m;
    }
    std::nth_element(omegas.begin(), omegas.begin() + omegas.size() / 2, omegas.end());
    const env_wave_condition c{sizeof(env_wave_condition), 0, omegas[omegas.size() / 2], 0.0, 0.0,
                               deepest->submergence};
    auto added_mass = [&](undertow_env *e) {
        double a[36], b[36];
        if (undertow_env_wave_radiation(e, &c, a, b) >= ENV_ERROR)
            throw Error(ENV_ERROR,
                        std::string("model waves: radiation: ") + undertow_last_error(e));
        return nlohmann::json{{"A11_kg", a[0]},     {"A22_kg", a[7]},
                              {"A33_kg", a[14]},    {"A55_kg_m2", a[28]},
                              {"A66_kg_m2", a[35]}, {"A35_kg_m", a[2 * 6 + 4]}};
    };
    return {{"omega_rad_s", c.omega},
            {"submergence_m", c.submergence},
            {"strips", added_mass(env_->by_depth.at(deepest->depth).added_mass->e)},
            {"corrected_3d", added_mass(env_->by_depth_3d.at(deepest->depth).added_mass->e)}};
}

WaveLoadPredictor::~WaveLoadPredictor() = default;

const std::vector<WaveLoadPredictor::Terms> &WaveLoadPredictor::terms_at(double offset,
                                                                         double current) const {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        auto it = cache_.find({offset, current});
        if (it != cache_.end()) return it->second;
    }
    std::vector<Terms> t(cond_.size());
    waves::Calibration cal;
    cal.heading_offset = offset;
    cal.current_along_waves = current;
    parallel_for(cond_.size(), threads_, [&](size_t i) {
        const WaveMeasurement &m = *cond_[i];
        const waves::Water water{.gravity = gravity_, .depth = m.depth};
        waves::WaveCondition c;
        try {
            c = waves::water_frame(water, cal, {m.omega, m.heading, m.speed, m.submergence});
        } catch (const Error &) { // blocked: admissible() says why
            t[i].omega_e = std::numeric_limits<double>::quiet_NaN();
            return;
        }
        const Instances::Pair &pair = env_->by_depth.at(m.depth);
        double oa[48], ob[48];
        transfer(pair.added_mass->e, c.omega, c.heading, m.speed, m.submergence, oa);
        transfer(pair.damping->e, c.omega, c.heading, m.speed, m.submergence, ob);
        for (int j = 0; j < 6; ++j) {
            t[i].fk[j] = term(oa, ENV_WAVE_TERM_FROUDE_KRYLOV, j);
            t[i].added_mass[j] = term(oa, ENV_WAVE_TERM_DIFFRACTION, j);
            t[i].fins[j] = term(oa, ENV_WAVE_TERM_FINS, j);
            t[i].damping[j] = term(ob, ENV_WAVE_TERM_DIFFRACTION, j);
        }
        if (auto it = env_->by_depth_3d.find(m.depth); it != env_->by_depth_3d.end()) {
            transfer(it->second.added_mass->e, c.omega, c.heading, m.speed, m.submergence, oa);
            transfer(it->second.damping->e, c.omega, c.heading, m.speed, m.submergence, ob);
            for (int j = 0; j < 6; ++j) {
                t[i].fk_3d[j] = term(oa, ENV_WAVE_TERM_FROUDE_KRYLOV, j) - t[i].fk[j];
                t[i].added_mass_3d[j] = term(oa, ENV_WAVE_TERM_DIFFRACTION, j) - t[i].added_mass[j];
                t[i].damping_3d[j] = term(ob, ENV_WAVE_TERM_DIFFRACTION, j) - t[i].damping[j];
            }
        }
        const double k = waves::wave_number(c.omega, water.depth, water.gravity);
        t[i].omega_e = waves::encounter_frequency(c.omega, k, m.speed, c.heading);
    });
    std::lock_guard<std::mutex> lock(mutex_);
    return cache_.emplace(std::make_pair(offset, current), std::move(t)).first->second;
}

bool WaveLoadPredictor::admissible(const WaveParameters &p, std::string *why) const {
    const waves::Calibration cal = calibration_of(p);
    for (const WaveMeasurement *m : cond_) {
        const waves::Water water{.gravity = gravity_, .depth = m->depth};
        try {
            waves::water_frame(water, cal, {m->omega, m->heading, m->speed, m->submergence});
        } catch (const Error &e) {
            if (why) *why = e.what();
            return false;
        }
    }
    return true;
}

std::vector<cplx> WaveLoadPredictor::predict(const WaveParameters &p) const {
    const auto &t = terms_at(p.heading_offset, p.current);
    const waves::Calibration cal = calibration_of(p);
    std::vector<cplx> out(rec_.rows.size());
    for (size_t r = 0; r < rec_.rows.size(); ++r) {
        const WaveMeasurement &m = rec_.rows[r];
        const Terms &c = t[condition_of_[r]];
        const int j = m.mode;
        const double on = p.corrections_3d;
        const cplx x = p.froude_krylov * (c.fk[j] + on * c.fk_3d[j]) +
                       p.added_mass * (c.added_mass[j] + on * c.added_mass_3d[j]) +
                       p.wave_damping * (c.damping[j] + on * c.damping_3d[j]) +
                       p.fin_lift * c.fins[j];
        out[r] = m.wave_amplitude * waves::reported_load_factor(cal, c.omega_e) *
                 p.channel[static_cast<size_t>(j)] * x;
    }
    return out;
}

std::vector<cplx> WaveLoadPredictor::acceleration_reference(const WaveParameters &p) const {
    const auto &t = terms_at(p.heading_offset, p.current);
    std::vector<cplx> out(rec_.rows.size());
    for (size_t r = 0; r < rec_.rows.size(); ++r)
        out[r] = t[condition_of_[r]].fk[rec_.rows[r].mode];
    return out;
}

std::vector<double> WaveLoadPredictor::encounter(const WaveParameters &p) const {
    const auto &t = terms_at(p.heading_offset, p.current);
    std::vector<double> out(rec_.rows.size());
    for (size_t r = 0; r < rec_.rows.size(); ++r) out[r] = t[condition_of_[r]].omega_e;
    return out;
}

std::vector<cplx> simulate_wave_loads(const nlohmann::json &config, const WaveRecord &rec,
                                      std::vector<std::string> &warnings, size_t threads) {
    std::vector<size_t> of;
    std::vector<const WaveMeasurement *> cond;
    group(rec, of, cond);
    std::map<double, std::unique_ptr<ModelInstance>> env;
    for (const WaveMeasurement *m : cond)
        if (!env.count(m->depth)) env[m->depth] = open_waves(with_depth(config, m->depth));
    std::vector<std::array<cplx, 6>> total(cond.size());
    std::vector<std::string> said(cond.size());
    parallel_for(cond.size(), threads, [&](size_t i) {
        const WaveMeasurement &m = *cond[i];
        undertow_env *e = env.at(m.depth)->e;
        double out[48];
        env_status s = ENV_OK;
        try {
            s = transfer(e, m.omega, m.heading, m.speed, m.submergence, out);
        } catch (const Error &x) {
            throw Error(ENV_ERROR, rec.file + ": row " + std::to_string(m.line) + ": " + x.what());
        }
        if (s == ENV_WARNING) said[i] = undertow_last_error(e);
        for (int j = 0; j < 6; ++j) total[i][j] = term(out, ENV_WAVE_TERM_TOTAL, j);
    });
    for (const auto &w : said)
        if (!w.empty() && std::find(warnings.begin(), warnings.end(), w) == warnings.end())
            warnings.push_back(w);
    std::vector<cplx> loads(rec.rows.size());
    for (size_t r = 0; r < rec.rows.size(); ++r)
        loads[r] = rec.rows[r].wave_amplitude * total[of[r]][rec.rows[r].mode];
    return loads;
}

} // namespace undertow::diagnose
