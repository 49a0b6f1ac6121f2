// The plugin author's side of the boundary: derive from undertow::Model,
// write a factory, and put UNDERTOW_PLUGIN(...) in one .cpp file. The macro
// generates every extern "C" entry point of env.h with argument checks and
// an exception guard, so no plugin writes the boundary by hand.
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string>

#include "undertow/env.h"
#include "undertow/sdk/config.hpp"
#include "undertow/sdk/error.hpp"
#include "undertow/sdk/log.hpp"

namespace undertow {

// A plugin's model. The boundary has already checked pointers, sizes and
// finiteness of t and of every coordinate, so overrides see clean input:
// n >= 1 points, all finite, interleaved xyz. Overrides must be safe to call
// concurrently (they are const).
class Model {
  public:
    virtual ~Model() = default;

    virtual env_status current(double t, std::span<const double> xyz, std::span<double> uvw) const;
    virtual env_status current_gradient(double t, std::span<const double> xyz,
                                        std::span<double> grad) const;
    virtual env_status wave(double t, const env_body_state &body, double wrench[6]) const;
    // Interface 1.2: 3 doubles per point in each of vel and acc.
    virtual env_status wave_kinematics(double t, std::span<const double> xyz, std::span<double> vel,
                                       std::span<double> acc) const;
    virtual env_status wave_transfer(const env_wave_condition &c, double out[48]) const;
    virtual env_status wave_radiation(const env_wave_condition &c, double added_mass[36],
                                      double damping[36]) const;
    virtual env_status wave_impulse_response(double submergence, double dt, size_t n,
                                             double added_mass_inf[36], double *kernel) const;
    // Interface 1.3.
    virtual env_status wave_mean_load(const env_wave_condition &c, double out[6]) const;
};

struct PluginDescription {
    const char *id;
    const char *version;
    const char *description;
    uint32_t capabilities;
    uint32_t interface_version; // newest interface version served
};

using ModelFactory = std::unique_ptr<Model> (*)(const Config &config, const Logger &log);

namespace boundary {
// The shared implementations behind the macro; they never throw.
env_status get_info(const PluginDescription &d, const env_loader_info *loader,
                    env_plugin_info *info) noexcept;
env_status create(ModelFactory factory, const char *config, const env_host_callbacks *host,
                  env_model **out) noexcept;
void destroy(env_model *model) noexcept;
const char *last_error(const env_model *model) noexcept;
env_status current_eval(env_model *model, double t, size_t n, const double *xyz,
                        double *uvw) noexcept;
env_status current_gradient(env_model *model, double t, size_t n, const double *xyz,
                            double *grad) noexcept;
env_status wave_eval(env_model *model, double t, const env_body_state *body,
                     double *wrench) noexcept;
env_status wave_kinematics(env_model *model, double t, size_t n, const double *xyz, double *vel,
                           double *acc) noexcept;
env_status wave_transfer(env_model *model, const env_wave_condition *c, double *out) noexcept;
env_status wave_radiation(env_model *model, const env_wave_condition *c, double *added_mass,
                          double *damping) noexcept;
env_status wave_impulse_response(env_model *model, double submergence, double dt, size_t n,
                                 double *added_mass_inf, double *kernel) noexcept;
env_status wave_mean_load(env_model *model, const env_wave_condition *c, double *out) noexcept;
} // namespace boundary

} // namespace undertow

// Defines the env.h entry points for one plugin library.
#define UNDERTOW_PLUGIN(FACTORY, ID, VERSION, DESCRIPTION, CAPABILITIES)                           \
    namespace {                                                                                    \
    constexpr undertow::PluginDescription undertow_plugin_description_{                            \
        ID, VERSION, DESCRIPTION, CAPABILITIES, ENV_INTERFACE_VERSION};                            \
    }                                                                                              \
    extern "C" {                                                                                   \
    ENV_EXPORT env_status env_get_info(const env_loader_info *loader, env_plugin_info *info) {     \
        return undertow::boundary::get_info(undertow_plugin_description_, loader, info);           \
    }                                                                                              \
    ENV_EXPORT env_status env_create(const char *config, const env_host_callbacks *host,           \
                                     env_model **out_model) {                                      \
        return undertow::boundary::create(&FACTORY, config, host, out_model);                      \
    }                                                                                              \
    ENV_EXPORT void env_destroy(env_model *model) { undertow::boundary::destroy(model); }          \
    ENV_EXPORT const char *env_last_error(const env_model *model) {                                \
        return undertow::boundary::last_error(model);                                              \
    }                                                                                              \
    ENV_EXPORT env_status env_current_eval(env_model *model, double t, size_t n,                   \
                                           const double *xyz, double *uvw) {                       \
        return undertow::boundary::current_eval(model, t, n, xyz, uvw);                            \
    }                                                                                              \
    ENV_EXPORT env_status env_current_gradient(env_model *model, double t, size_t n,               \
                                               const double *xyz, double *grad) {                  \
        return undertow::boundary::current_gradient(model, t, n, xyz, grad);                       \
    }                                                                                              \
    ENV_EXPORT env_status env_wave_eval(env_model *model, double t, const env_body_state *body,    \
                                        double wrench[6]) {                                        \
        return undertow::boundary::wave_eval(model, t, body, wrench);                              \
    }                                                                                              \
    ENV_EXPORT env_status env_wave_kinematics(env_model *model, double t, size_t n,                \
                                              const double *xyz, double *vel, double *acc) {       \
        return undertow::boundary::wave_kinematics(model, t, n, xyz, vel, acc);                    \
    }                                                                                              \
    ENV_EXPORT env_status env_wave_transfer(env_model *model, const env_wave_condition *condition, \
                                            double *out) {                                         \
        return undertow::boundary::wave_transfer(model, condition, out);                           \
    }                                                                                              \
    ENV_EXPORT env_status env_wave_radiation(env_model *model,                                     \
                                             const env_wave_condition *condition,                  \
                                             double *added_mass, double *damping) {                \
        return undertow::boundary::wave_radiation(model, condition, added_mass, damping);          \
    }                                                                                              \
    ENV_EXPORT env_status env_wave_impulse_response(env_model *model, double submergence,          \
                                                    double dt, size_t n, double *added_mass_inf,   \
                                                    double *kernel) {                              \
        return undertow::boundary::wave_impulse_response(model, submergence, dt, n,                \
                                                         added_mass_inf, kernel);                  \
    }                                                                                              \
    ENV_EXPORT env_status env_wave_mean_load(env_model *model,                                     \
                                             const env_wave_condition *condition, double *out) {   \
        return undertow::boundary::wave_mean_load(model, condition, out);                          \
    }                                                                                              \
    }
