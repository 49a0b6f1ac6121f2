// include/undertow/radiation.h over radiation_fit: arguments checked, no
// exception across the boundary, messages kept per thread.
#include <atomic>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "radiation_fit.hpp"
#include "undertow/radiation.h"
#include "undertow/sdk/recent_messages.hpp"

struct undertow_radiation {
    undertow::radiation::Fit fit;
    undertow::radiation::Stepper stepper;
    double dt;
    uint64_t id;
};

namespace {

undertow::RecentMessages &messages() {
    thread_local undertow::RecentMessages store;
    return store;
}
std::atomic<uint64_t> next_id{1};

env_status fail(const undertow_radiation *model, const std::string &msg) {
    try {
        messages().slot(model ? model->id : 0) = msg;
    } catch (...) {
    }
    return ENV_ERROR;
}

// The kernel is sampled at 0.05 s for 60 s and fitted as a continuous
// function of time; the step of any dt is then exact for its filters.
constexpr double kSampleStep = 0.05, kSampleSpan = 60.0;

} // namespace

extern "C" {

ENV_EXPORT env_status undertow_radiation_fit(undertow_env *env, double submergence, double dt,
                                             double tolerance, undertow_radiation **out) {
    if (!out) return fail(nullptr, "undertow_radiation_fit: out is NULL");
    *out = nullptr;
    if (!env) return fail(nullptr, "undertow_radiation_fit: env is NULL");
    if (!(dt >= 1e-4 && dt <= 1))
        return fail(nullptr, "undertow_radiation_fit: dt " + std::to_string(dt) +
                                 " s is outside [1e-4, 1] s");
    if (!(tolerance >= 1e-4 && tolerance <= 0.5))
        return fail(nullptr, "undertow_radiation_fit: tolerance " + std::to_string(tolerance) +
                                 " is outside [1e-4, 0.5]");
    try {
        const double h = kSampleStep;
        const size_t n = static_cast<size_t>(std::ceil(kSampleSpan / h)) + 1;
        std::vector<double> ainf(36), kernel(36 * n);
        const env_status st =
            undertow_env_wave_impulse_response(env, submergence, h, n, ainf.data(), kernel.data());
        if (st >= ENV_DISCARD) {
            const char *why = undertow_last_error(env);
            return fail(nullptr, std::string("undertow_radiation_fit: the kernel: ") +
                                     (why ? why : "no message"));
        }
        std::vector<undertow::radiation::Matrix6d> samples(n);
        for (size_t i = 0; i < n; ++i)
            samples[i] =
                Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(&kernel[36 * i]);
        undertow::radiation::Fit fit = undertow::radiation::fit_kernel(samples, h, tolerance);
        undertow::radiation::Stepper stepper(fit, dt);
        auto model = std::make_unique<undertow_radiation>(
            undertow_radiation{std::move(fit), std::move(stepper), dt, next_id++});
        const bool met = model->fit.met;
        const double error = model->fit.error;
        *out = model.release();
        if (!met) {
            fail(nullptr, "undertow_radiation_fit: the closest fit tried has a relative error of " +
                              std::to_string(error) + ", above the tolerance " +
                              std::to_string(tolerance));
            return ENV_WARNING;
        }
        return ENV_OK;
    } catch (const std::exception &e) {
        return fail(nullptr, std::string("undertow_radiation_fit: ") + e.what());
    } catch (...) {
        return fail(nullptr, "undertow_radiation_fit: failed");
    }
}

ENV_EXPORT env_status undertow_radiation_get_report(const undertow_radiation *model,
                                                    undertow_radiation_report *out) {
    if (!model || !out) return fail(model, "undertow_radiation_get_report: NULL argument");
    if (out->struct_size < sizeof(undertow_radiation_report))
        return fail(model, "undertow_radiation_get_report: struct_size " +
                               std::to_string(out->struct_size) + " is smaller than " +
                               std::to_string(sizeof(undertow_radiation_report)));
    out->terms = static_cast<uint32_t>(model->fit.terms.size());
    out->state_size = model->stepper.state_size;
    out->dt = model->dt;
    out->kernel_length = model->fit.length;
    out->fit_error = model->fit.error;
    return ENV_OK;
}

ENV_EXPORT env_status undertow_radiation_step(const undertow_radiation *model, size_t n,
                                              const double *velocity, double *state,
                                              double *force) {
    if (!model) return fail(nullptr, "undertow_radiation_step: model is NULL");
    if (n == 0) return ENV_OK;
    if (!velocity || !state || !force) return fail(model, "undertow_radiation_step: NULL buffer");
    if (n > (SIZE_MAX / sizeof(double)) / model->stepper.state_size)
        return fail(model, "undertow_radiation_step: n is too large");
    size_t bad = 0, first_bad = 0;
    for (size_t v = 0; v < n; ++v)
        if (!model->stepper.step(velocity + 6 * v, state + model->stepper.state_size * v,
                                 force + 6 * v)) {
            for (int i = 0; i < 6; ++i) force[6 * v + static_cast<size_t>(i)] = NAN;
            if (bad++ == 0) first_bad = v;
        }
    if (bad)
        return fail(model, "undertow_radiation_step: " + std::to_string(bad) +
                               " vehicle(s) with a non-finite velocity (the first: " +
                               std::to_string(first_bad) + "); their state is unchanged");
    return ENV_OK;
}

ENV_EXPORT env_status undertow_radiation_kernel(const undertow_radiation *model, double t,
                                                double *kernel) {
    if (!model || !kernel) return fail(model, "undertow_radiation_kernel: NULL argument");
    if (!(t >= 0) || !std::isfinite(t))
        return fail(model, "undertow_radiation_kernel: t must be finite and >= 0");
    const undertow::radiation::Matrix6d k = model->fit.kernel(t);
    Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>> row_major(kernel);
    row_major = k;
    return ENV_OK;
}

ENV_EXPORT void undertow_radiation_destroy(undertow_radiation *model) { delete model; }

ENV_EXPORT const char *undertow_radiation_last_error(const undertow_radiation *model) {
    return messages().find(model ? model->id : 0);
}

} // extern "C"
