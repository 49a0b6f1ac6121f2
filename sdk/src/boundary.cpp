// The one place where C calls become C++ calls: argument checks, the
// exception guard and the per-thread error messages of env_last_error.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <new>
#include <span>
#include <string>
#include <vector>

#include "undertow/sdk/limits.hpp"
#include "undertow/sdk/plugin.hpp"
#include "undertow/sdk/recent_messages.hpp"

struct env_model {
    uint64_t uid;
    std::unique_ptr<undertow::Model> model;
    undertow::Logger log;
};

namespace undertow {

namespace {

std::atomic<uint64_t> g_next_uid{1};

// Beyond about 30 million years from the epoch no ocean model means
// anything, and phases and knot indices start to overflow (found by fuzz_eval).
constexpr double kMaxAbsTime = 1e15;

// Messages are kept per thread so that concurrent evals on one model never
// race on a shared string (undertow/sdk/recent_messages.hpp).
struct ErrorSlots {
    std::string create_error;
    RecentMessages recent;
    std::string pending;
    bool has_pending = false;
};

ErrorSlots &slots() {
    thread_local ErrorSlots s;
    return s;
}

void set_model_error(const env_model *m, const std::string &msg) noexcept {
    try {
        if (m)
            slots().recent.slot(m->uid) = msg;
        else
            slots().create_error = msg;
    } catch (...) {
    }
}

env_status fail(const env_model *m, env_status st, const std::string &msg) noexcept {
    set_model_error(m, msg);
    return st;
}

// Runs an eval body with the guard: exceptions become statuses, and a
// message the model reported goes to env_last_error.
template <class Fn> env_status guarded(const env_model *m, const char *what, Fn &&fn) noexcept {
    try {
        slots().has_pending = false;
        env_status st = fn();
        if (st != ENV_OK) {
            ErrorSlots &s = slots();
            set_model_error(m, s.has_pending
                                   ? s.pending
                                   : std::string(what) + " returned status " + std::to_string(st));
        }
        return st;
    } catch (const Error &e) {
        return fail(m, e.status(), std::string(what) + ": " + e.what());
    } catch (const std::bad_alloc &) {
        return fail(m, ENV_ERROR, std::string(what) + ": out of memory");
    } catch (const std::exception &e) {
        return fail(m, ENV_ERROR, std::string(what) + ": " + e.what());
    } catch (...) {
        return fail(m, ENV_ERROR, std::string(what) + ": unknown exception");
    }
}

bool finite_all(const double *v, size_t n) {
    for (size_t i = 0; i < n; ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

// Points with a non-finite coordinate are set aside this many at a time, so
// that a batch with one bad point costs no copy of the batch.
constexpr size_t kChunkPoints = 4096;

// Shared by the point-wise evals: checks the call, then hands the model only
// finite points; points with a non-finite coordinate get NaN and DISCARD.
// K output buffers, each with its stride in doubles per point. A clean batch
// is evaluated in place; otherwise the good points go through in chunks of
// kChunkPoints.
template <size_t K, class Eval>
env_status pointwise(env_model *model, const char *what, double t, size_t n, const double *xyz,
                     const std::array<double *, K> &out, const std::array<size_t, K> &stride,
                     Eval &&eval) noexcept {
    if (!model) return fail(nullptr, ENV_ERROR, std::string(what) + ": model is NULL");
    if (n == 0) return ENV_OK;
    // The largest buffer the call touches, in bytes, must be addressable.
    size_t widest = 3;
    for (size_t s : stride) widest = std::max(widest, s);
    if (n > std::numeric_limits<size_t>::max() / (sizeof(double) * widest))
        return fail(model, ENV_ERROR,
                    std::string(what) + ": n = " + std::to_string(n) +
                        " points overflows the buffer size");
    if (!xyz) return fail(model, ENV_ERROR, std::string(what) + ": xyz is NULL with n > 0");
    for (double *o : out)
        if (!o)
            return fail(model, ENV_ERROR,
                        std::string(what) + ": an output buffer is NULL with n > 0");
    if (!std::isfinite(t))
        return fail(model, ENV_ERROR, std::string(what) + ": time t is not finite");
    if (std::fabs(t) > kMaxAbsTime)
        return fail(model, ENV_ERROR,
                    std::string(what) + ": time t = " + std::to_string(t) +
                        " s is beyond +-1e15 s from the epoch");
    return guarded(model, what, [&]() -> env_status {
        size_t bad = 0, first_bad = 0; // points with a non-finite coordinate
        for (size_t p = 0; p < n; ++p)
            if (!(std::isfinite(xyz[3 * p]) && std::isfinite(xyz[3 * p + 1]) &&
                  std::isfinite(xyz[3 * p + 2]))) {
                if (bad++ == 0) first_bad = p;
            }
        auto spans = [&](std::array<double *, K> base, size_t points) {
            std::array<std::span<double>, K> s;
            for (size_t k = 0; k < K; ++k) s[k] = std::span<double>(base[k], stride[k] * points);
            return s;
        };
        // A point whose input is finite but whose output is not is discarded
        // with the reason, never returned as valid.
        auto non_finite_results = [&](size_t b, size_t e) {
            size_t count = 0;
            for (size_t p = b; p < e; ++p) {
                const double *q = xyz + 3 * p;
                if (!(std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]))) continue;
                bool ok = true;
                for (size_t k = 0; k < K; ++k)
                    ok = ok && finite_all(out[k] + stride[k] * p, stride[k]);
                if (!ok) {
                    ++count;
                    for (size_t k = 0; k < K; ++k)
                        for (size_t c = 0; c < stride[k]; ++c)
                            out[k][stride[k] * p + c] = std::numeric_limits<double>::quiet_NaN();
                }
            }
            return count;
        };
        auto judged = [&](env_status st) {
            if (st >= ENV_DISCARD) return st;
            const size_t lost = non_finite_results(0, n);
            if (lost == 0 && bad == 0) return st;
            std::string m;
            if (bad)
                m = std::to_string(bad) + " of " + std::to_string(n) +
                    " points have a non-finite coordinate (first at index " +
                    std::to_string(first_bad) + ")";
            if (lost)
                m += (m.empty() ? "" : "; ") + std::to_string(lost) + " of " + std::to_string(n) +
                     " points gave a non-finite result (beyond the model's range)";
            report(m + "; their output is NaN");
            return ENV_DISCARD;
        };
        if (bad == 0) return judged(eval(t, std::span<const double>(xyz, 3 * n), spans(out, n)));
        std::vector<double> chunk_xyz;
        std::array<std::vector<double>, K> chunk_out;
        std::vector<size_t> index;
        chunk_xyz.reserve(3 * kChunkPoints);
        index.reserve(kChunkPoints);
        env_status worst = ENV_OK;
        auto flush = [&]() {
            if (index.empty()) return;
            std::array<double *, K> base;
            for (size_t k = 0; k < K; ++k) {
                chunk_out[k].resize(stride[k] * index.size());
                base[k] = chunk_out[k].data();
            }
            worst = std::max(worst, eval(t, chunk_xyz, spans(base, index.size())));
            for (size_t j = 0; j < index.size(); ++j)
                for (size_t k = 0; k < K; ++k)
                    std::memcpy(out[k] + stride[k] * index[j], chunk_out[k].data() + stride[k] * j,
                                stride[k] * sizeof(double));
            chunk_xyz.clear();
            index.clear();
        };
        for (size_t p = 0; p < n && worst < ENV_DISCARD; ++p) {
            const double *q = xyz + 3 * p;
            if (std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2])) {
                chunk_xyz.insert(chunk_xyz.end(), q, q + 3);
                index.push_back(p);
                if (index.size() == kChunkPoints) flush();
            } else {
                for (size_t k = 0; k < K; ++k)
                    for (size_t c = 0; c < stride[k]; ++c)
                        out[k][stride[k] * p + c] = std::numeric_limits<double>::quiet_NaN();
            }
        }
        flush();
        return judged(worst);
    });
}

// No non-finite number leaves with a status below ERROR: a result the model
// could not give is an error with the reason, whatever the model said.
env_status check_outputs(const env_model *model, const char *what, env_status st,
                         std::initializer_list<std::pair<const double *, size_t>> outputs) {
    if (st >= ENV_ERROR) return st;
    for (const auto &[v, n] : outputs)
        if (!finite_all(v, n))
            return fail(model, ENV_ERROR,
                        std::string(what) +
                            ": the model gave a non-finite result for finite input (an input "
                            "beyond the model's range?); nothing valid was written");
    return st;
}

} // namespace

void report(const std::string &message) {
    ErrorSlots &s = slots();
    s.pending = message;
    s.has_pending = true;
}

env_status Model::current(double, std::span<const double>, std::span<double>) const {
    throw Error(ENV_ERROR, "this plugin has no currents (capability ENV_CAP_CURRENTS not set)");
}
env_status Model::current_gradient(double, std::span<const double>, std::span<double>) const {
    throw Error(
        ENV_ERROR,
        "this plugin has no current gradient (capability ENV_CAP_CURRENT_GRADIENT not set)");
}
env_status Model::wave(double, const env_body_state &, double *) const {
    throw Error(ENV_ERROR, "this plugin has no wave loads (capability ENV_CAP_WAVES not set)");
}
env_status Model::wave_kinematics(double, std::span<const double>, std::span<double>,
                                  std::span<double>) const {
    throw Error(ENV_ERROR,
                "this plugin has no wave kinematics (capability ENV_CAP_WAVE_KINEMATICS not set)");
}
env_status Model::wave_transfer(const env_wave_condition &, double *) const {
    throw Error(ENV_ERROR,
                "this plugin has no transfer functions (capability ENV_CAP_WAVE_TRANSFER not set)");
}
env_status Model::wave_radiation(const env_wave_condition &, double *, double *) const {
    throw Error(ENV_ERROR,
                "this plugin has no radiation model (capability ENV_CAP_WAVE_TRANSFER not set)");
}
env_status Model::wave_impulse_response(double, double, size_t, double *, double *) const {
    throw Error(ENV_ERROR,
                "this plugin has no radiation model (capability ENV_CAP_WAVE_TRANSFER not set)");
}
env_status Model::wave_mean_load(const env_wave_condition &, double *) const {
    throw Error(ENV_ERROR, "this plugin has no mean second-order wave load (capability "
                           "ENV_CAP_WAVE_MEAN_LOAD not set)");
}

namespace boundary {

env_status get_info(const PluginDescription &d, const env_loader_info *loader,
                    env_plugin_info *info) noexcept {
    if (!loader) return fail(nullptr, ENV_ERROR, "env_get_info: loader is NULL");
    if (!info) return fail(nullptr, ENV_ERROR, "env_get_info: info is NULL");
    if (loader->struct_size < offsetof(env_loader_info, reserved0))
        return fail(nullptr, ENV_ERROR,
                    "env_get_info: loader->struct_size " + std::to_string(loader->struct_size) +
                        " is too small");
    if (info->struct_size < offsetof(env_plugin_info, plugin_id))
        return fail(nullptr, ENV_ERROR,
                    "env_get_info: info->struct_size " + std::to_string(info->struct_size) +
                        " is too small");
    const uint32_t lo = loader->min_version, hi = loader->max_version;
    // A plugin of interface M.m serves every M.0 .. M.m; answer the newest
    // of those that the host accepts.
    const uint32_t mine = d.interface_version;
    const uint32_t oldest = ENV_MAKE_VERSION(ENV_VERSION_MAJOR(mine), 0);
    uint32_t chosen = hi < mine ? hi : mine;
    if (lo > hi || chosen < lo || chosen < oldest) chosen = 0;
    if (chosen == 0)
        return fail(nullptr, ENV_ERROR,
                    "env_get_info: plugin " + std::string(d.id) + " serves interface " +
                        std::to_string(ENV_VERSION_MAJOR(d.interface_version)) + ".0-" +
                        std::to_string(ENV_VERSION_MAJOR(d.interface_version)) + "." +
                        std::to_string(ENV_VERSION_MINOR(d.interface_version)) +
                        ", outside the offered range " + std::to_string(ENV_VERSION_MAJOR(lo)) +
                        "." + std::to_string(ENV_VERSION_MINOR(lo)) + "-" +
                        std::to_string(ENV_VERSION_MAJOR(hi)) + "." +
                        std::to_string(ENV_VERSION_MINOR(hi)));
    env_plugin_info out{};
    out.struct_size = sizeof(env_plugin_info);
    out.version = chosen;
    out.capabilities = d.capabilities;
    if (ENV_VERSION_MINOR(chosen) < 1) out.capabilities &= ~ENV_CAP_CURRENT_GRADIENT;
    if (ENV_VERSION_MINOR(chosen) < 2)
        out.capabilities &= ~(ENV_CAP_WAVE_KINEMATICS | ENV_CAP_WAVE_TRANSFER);
    out.plugin_id = d.id;
    out.plugin_version = d.version;
    out.description = d.description;
    size_t n = info->struct_size < sizeof(out) ? info->struct_size : sizeof(out);
    uint32_t caller_size = info->struct_size;
    std::memcpy(info, &out, n);
    info->struct_size =
        caller_size < sizeof(out) ? caller_size : static_cast<uint32_t>(sizeof(out));
    return ENV_OK;
}

env_status create(ModelFactory factory, const char *config, const env_host_callbacks *host,
                  env_model **out) noexcept {
    if (!out) return fail(nullptr, ENV_ERROR, "env_create: out_model is NULL");
    *out = nullptr;
    if (!config)
        return fail(nullptr, ENV_ERROR, "env_create: config is NULL (pass \"{}\" for defaults)");
    if (host && host->struct_size != 0 && host->struct_size < offsetof(env_host_callbacks, user))
        return fail(nullptr, ENV_ERROR, "env_create: host->struct_size is too small");
    try {
        Logger log(host);
        Config cfg = Config::parse(config);
        std::unique_ptr<Model> model = factory(cfg, log);
        cfg.check_all_keys_used();
        for (const std::string &note : cfg.notes()) log.info(note);
        auto *m = new env_model{g_next_uid.fetch_add(1), std::move(model), log};
        *out = m;
        return ENV_OK;
    } catch (const Error &e) {
        return fail(nullptr, e.status() < ENV_ERROR ? ENV_ERROR : e.status(),
                    std::string("env_create: ") + e.what());
    } catch (const std::bad_alloc &) {
        return fail(nullptr, ENV_ERROR, "env_create: out of memory");
    } catch (const std::exception &e) {
        return fail(nullptr, ENV_ERROR, std::string("env_create: ") + e.what());
    } catch (...) {
        return fail(nullptr, ENV_ERROR, "env_create: unknown exception");
    }
}

void destroy(env_model *model) noexcept {
    try {
        delete model;
    } catch (...) {
    }
}

const char *last_error(const env_model *model) noexcept {
    try {
        if (!model) return slots().create_error.c_str();
        return slots().recent.find(model->uid);
    } catch (...) {
        return "";
    }
}

env_status current_eval(env_model *model, double t, size_t n, const double *xyz,
                        double *uvw) noexcept {
    return pointwise<1>(model, "env_current_eval", t, n, xyz, {uvw}, {3},
                        [&](double tt, std::span<const double> p, auto o) {
                            return model->model->current(tt, p, o[0]);
                        });
}

env_status current_gradient(env_model *model, double t, size_t n, const double *xyz,
                            double *grad) noexcept {
    return pointwise<1>(model, "env_current_gradient", t, n, xyz, {grad}, {4},
                        [&](double tt, std::span<const double> p, auto o) {
                            return model->model->current_gradient(tt, p, o[0]);
                        });
}

env_status wave_eval(env_model *model, double t, const env_body_state *body,
                     double *wrench) noexcept {
    if (!model) return fail(nullptr, ENV_ERROR, "env_wave_eval: model is NULL");
    if (!body) return fail(model, ENV_ERROR, "env_wave_eval: body is NULL");
    if (!wrench) return fail(model, ENV_ERROR, "env_wave_eval: wrench is NULL");
    if (body->struct_size < sizeof(env_body_state))
        return fail(model, ENV_ERROR,
                    "env_wave_eval: body->struct_size " + std::to_string(body->struct_size) +
                        " is smaller than sizeof(env_body_state) = " +
                        std::to_string(sizeof(env_body_state)));
    if (!std::isfinite(t)) return fail(model, ENV_ERROR, "env_wave_eval: time t is not finite");
    if (std::fabs(t) > kMaxAbsTime)
        return fail(model, ENV_ERROR, "env_wave_eval: time t is beyond +-1e15 s from the epoch");
    if (!finite_all(body->position, 3) || !finite_all(body->orientation, 4) ||
        !finite_all(body->linear_velocity, 3) || !finite_all(body->angular_velocity, 3))
        return fail(model, ENV_ERROR, "env_wave_eval: body state has a non-finite field");
    const double *q = body->orientation;
    double qn = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if (std::fabs(qn - 1.0) > 1e-6)
        return fail(model, ENV_ERROR,
                    "env_wave_eval: orientation is not a unit quaternion (|q|^2 = " +
                        std::to_string(qn) + ")");
    // Physical ranges: no vehicle moves at 100 m/s or turns at 100 rad/s,
    // and a position beyond 1e8 m from the origin is off the planet.
    for (int c = 0; c < 3; ++c)
        if (std::fabs(body->linear_velocity[c]) > 100 ||
            std::fabs(body->angular_velocity[c]) > 100 || std::fabs(body->position[c]) > 1e8)
            return fail(model, ENV_ERROR,
                        "env_wave_eval: body state out of range (|velocity| <= 100 m/s, "
                        "|angular velocity| <= 100 rad/s, |position| <= 1e8 m per component)");
    const env_status st =
        guarded(model, "env_wave_eval", [&]() { return model->model->wave(t, *body, wrench); });
    return check_outputs(model, "env_wave_eval", st, {{wrench, 6}});
}

env_status wave_kinematics(env_model *model, double t, size_t n, const double *xyz, double *vel,
                           double *acc) noexcept {
    if (!model) return fail(nullptr, ENV_ERROR, "env_wave_kinematics: model is NULL");
    if (n == 0) return ENV_OK;
    // Validated before anything is allocated; nothing is (the model writes
    // into the caller's two buffers).
    return pointwise<2>(model, "env_wave_kinematics", t, n, xyz, {vel, acc}, {3, 3},
                        [&](double tt, std::span<const double> p, auto o) {
                            return model->model->wave_kinematics(tt, p, o[0], o[1]);
                        });
}

namespace {
env_status check_condition(const env_model *model, const char *what, const env_wave_condition *c) {
    if (!c) return fail(model, ENV_ERROR, std::string(what) + ": condition is NULL");
    if (c->struct_size < sizeof(env_wave_condition))
        return fail(model, ENV_ERROR,
                    std::string(what) + ": condition->struct_size " +
                        std::to_string(c->struct_size) +
                        " is smaller than sizeof(env_wave_condition) = " +
                        std::to_string(sizeof(env_wave_condition)));
    // Below 1e-6 rad/s there is no wave, and the wave number underflows to
    // zero (found by fuzz_eval: omega = 1e-323).
    const std::string problem =
        limits::wave_condition_problem(c->omega, c->heading, c->speed, c->submergence);
    if (!problem.empty()) return fail(model, ENV_ERROR, std::string(what) + ": " + problem);
    return ENV_OK;
}
} // namespace

env_status wave_transfer(env_model *model, const env_wave_condition *c, double *out) noexcept {
    if (!model) return fail(nullptr, ENV_ERROR, "env_wave_transfer: model is NULL");
    if (!out) return fail(model, ENV_ERROR, "env_wave_transfer: out is NULL");
    if (env_status st = check_condition(model, "env_wave_transfer", c)) return st;
    const env_status st =
        guarded(model, "env_wave_transfer", [&]() { return model->model->wave_transfer(*c, out); });
    return check_outputs(model, "env_wave_transfer", st, {{out, 48}});
}

env_status wave_radiation(env_model *model, const env_wave_condition *c, double *added_mass,
                          double *damping) noexcept {
    if (!model) return fail(nullptr, ENV_ERROR, "env_wave_radiation: model is NULL");
    if (!added_mass || !damping)
        return fail(model, ENV_ERROR, "env_wave_radiation: added_mass or damping is NULL");
    if (env_status st = check_condition(model, "env_wave_radiation", c)) return st;
    const env_status st = guarded(model, "env_wave_radiation", [&]() {
        return model->model->wave_radiation(*c, added_mass, damping);
    });
    return check_outputs(model, "env_wave_radiation", st, {{added_mass, 36}, {damping, 36}});
}

env_status wave_impulse_response(env_model *model, double submergence, double dt, size_t n,
                                 double *added_mass_inf, double *kernel) noexcept {
    if (!model) return fail(nullptr, ENV_ERROR, "env_wave_impulse_response: model is NULL");
    if (!added_mass_inf)
        return fail(model, ENV_ERROR, "env_wave_impulse_response: added_mass_inf is NULL");
    if (n > 0 && !kernel)
        return fail(model, ENV_ERROR, "env_wave_impulse_response: kernel is NULL with n > 0");
    if (n > 1000000)
        return fail(model, ENV_ERROR,
                    "env_wave_impulse_response: n = " + std::to_string(n) + " exceeds 1e6 samples");
    if (!std::isfinite(submergence) || !(submergence > 0) || submergence > 1e5)
        return fail(model, ENV_ERROR,
                    "env_wave_impulse_response: submergence must be in (0, 1e5] m");
    if (!std::isfinite(dt) || !(dt > 0) || dt > 1e4)
        return fail(model, ENV_ERROR, "env_wave_impulse_response: dt must be in (0, 1e4] s");
    const env_status st = guarded(model, "env_wave_impulse_response", [&]() {
        return model->model->wave_impulse_response(submergence, dt, n, added_mass_inf, kernel);
    });
    return check_outputs(model, "env_wave_impulse_response", st,
                         {{added_mass_inf, 36}, {kernel, 36 * n}});
}

env_status wave_mean_load(env_model *model, const env_wave_condition *c, double *out) noexcept {
    if (!model) return fail(nullptr, ENV_ERROR, "env_wave_mean_load: model is NULL");
    if (!out) return fail(model, ENV_ERROR, "env_wave_mean_load: out is NULL");
    if (env_status st = check_condition(model, "env_wave_mean_load", c)) return st;
    const env_status st = guarded(model, "env_wave_mean_load",
                                  [&]() { return model->model->wave_mean_load(*c, out); });
    return check_outputs(model, "env_wave_mean_load", st, {{out, 6}});
}

} // namespace boundary
} // namespace undertow
