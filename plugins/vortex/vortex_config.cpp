#include "undertow/vortex/vortex_config.hpp"

#include <cmath>
#include <vector>

#include "undertow/sdk/error.hpp"
#include "undertow/vortex/vortex_field.hpp"

namespace undertow::vortex {

namespace {

Variation read_variation(const Config &c, const Variation &d) {
    Variation v;
    v.position_m = c.number("position_m", d.position_m, 0.0, 1e6);
    v.circulation = c.number("circulation", d.circulation, 0.0, 1e6);
    v.core_radius_m = c.number("core_radius_m", d.core_radius_m, 0.0, 1e6);
    return v;
}

} // namespace

double surface_mean_speed(const VortexFieldParams &p) {
    VortexFieldParams q = p;
    q.layers = 1;
    q.noise.enabled = false;
    VortexField f(q);
    const int n = 101;
    std::vector<double> xyz;
    xyz.reserve(3 * n * n);
    const auto [xmin, xmax, ymin, ymax] = p.domain_m;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            xyz.push_back(xmin + (xmax - xmin) * i / (n - 1));
            xyz.push_back(ymin + (ymax - ymin) * j / (n - 1));
            xyz.push_back(0.0);
        }
    std::vector<double> uvw(xyz.size());
    f.velocity(0.0, xyz, uvw);
    double sum = 0.0;
    for (size_t k = 0; k < uvw.size() / 3; ++k) sum += std::hypot(uvw[3 * k], uvw[3 * k + 1]);
    return sum / (n * n);
}

VortexFieldParams read_vortex_config(const Config &c) {
    VortexFieldParams p;
    const std::string profile = c.choice("profile", "default", {"default", "study"});
    if (profile == "study") {
        // The seed's model study (section 4.1): 1000 m square, 40-60
        // vortices, velocity x 2, layers every 10 m down to 1000 m.
        p.domain_m = {-500.0, 500.0, -500.0, 500.0};
        p.vortices_min = 40;
        p.vortices_max = 60;
        p.velocity_scale = 2.0;
        p.layers = 101;
        p.layer_spacing_m = 10.0;
    }
    p.seed = static_cast<uint64_t>(c.integer("seed", 1, 0, INT64_MAX));

    auto count =
        c.interval("vortices_per_layer",
                   {static_cast<double>(p.vortices_min), static_cast<double>(p.vortices_max)}, 1.0,
                   kMaxVorticesPerLayer);
    if (std::floor(count.first) != count.first || std::floor(count.second) != count.second)
        throw Error(ENV_ERROR, "config key 'vortices_per_layer': expected whole numbers");
    p.vortices_min = static_cast<int>(count.first);
    p.vortices_max = static_cast<int>(count.second);
    p.layers = static_cast<int>(c.integer("layers", p.layers, 1, kMaxLayers));
    if (static_cast<long long>(p.vortices_max) * p.layers > kMaxVortexTerms)
        throw Error(ENV_ERROR,
                    "config keys 'vortices_per_layer' x 'layers' = " +
                        std::to_string(static_cast<long long>(p.vortices_max) * p.layers) +
                        " vortices exceeds the limit of " + std::to_string(kMaxVortexTerms));
    p.layer_spacing_m = c.number("layer_spacing_m", p.layer_spacing_m, 0.01, 1e5);

    std::vector<double> dom =
        c.numbers("domain_m", {p.domain_m.begin(), p.domain_m.end()}, 4, -1e8, 1e8);
    if (!(dom[0] < dom[1]) || !(dom[2] < dom[3]))
        throw Error(ENV_ERROR, "config key 'domain_m': expected [x_min, x_max, y_min, y_max] with "
                               "x_min < x_max and y_min < y_max");
    p.domain_m = {dom[0], dom[1], dom[2], dom[3]};

    auto circ = c.interval("circulation_range", {p.circulation_min, p.circulation_max}, 0.0, 1e7);
    p.circulation_min = circ.first;
    p.circulation_max = circ.second;
    auto core = c.interval("core_radius_range", {p.core_radius_min, p.core_radius_max}, 1e-3, 1e7);
    p.core_radius_min = core.first;
    p.core_radius_max = core.second;
    p.sign = c.choice("circulation_sign", "random", {"random", "positive"}) == "positive"
                 ? CirculationSign::Positive
                 : CirculationSign::Random;
    p.blend = c.choice("vertical_blend", "smooth", {"smooth", "linear"}) == "linear"
                  ? Blend::Linear
                  : Blend::Smooth;

    const Config dv = c.child("depth_variation");
    p.depth.transition_depth_m =
        dv.number("transition_depth_m", p.depth.transition_depth_m, 0.0, 1e6);
    p.depth.shallow = read_variation(dv.child("shallow"), p.depth.shallow);
    p.depth.deep = read_variation(dv.child("deep"), p.depth.deep);

    p.time.mode = c.choice("time_evolution", "smooth", {"smooth", "step"}) == "step"
                      ? TimeMode::Step
                      : TimeMode::Smooth;
    p.time.change_period_s = c.number("change_period_s", p.time.change_period_s, 1e-3, 1e9);
    const Config tv = c.child("time_variation");
    if (p.time.mode == TimeMode::Step)
        p.time.step = read_variation(tv, p.time.step);
    else
        p.time.smooth = read_variation(tv, p.time.smooth);

    const Config nz = c.child("noise");
    ForecastNoise &n = p.noise;
    n.enabled = nz.boolean("enabled", n.enabled);
    n.forecast_time_s = nz.number("forecast_time_s", n.forecast_time_s, -1e12, 1e12);
    n.forecast_step_s = nz.number("forecast_step_s", n.forecast_step_s, 1e-3, 1e9);
    n.growth_per_step = nz.number("growth_per_step", n.growth_per_step, 0.0, 10.0);
    n.cap_fraction = nz.number("cap_fraction", n.cap_fraction, 0.0, 10.0);
    n.correlation_length_m = nz.number("correlation_length_m", n.correlation_length_m, 1e-3, 1e8);
    n.correlation_depth_m = nz.number("correlation_depth_m", n.correlation_depth_m, 1e-3, 1e8);
    n.correlation_time_s = nz.number("correlation_time_s", n.correlation_time_s, 1e-3, 1e12);
    n.modes = static_cast<int>(nz.integer("modes", n.modes, 1, kMaxNoiseModes));

    const bool has_scale = c.has("velocity_scale"), has_target = c.has("target_mean_speed_m_s");
    if (has_scale && has_target)
        throw Error(ENV_ERROR, "config keys 'velocity_scale' and 'target_mean_speed_m_s' exclude "
                               "each other: give a scale, or a speed to calibrate it to");
    p.velocity_scale = c.number("velocity_scale", p.velocity_scale, 0.0, 1e4);
    const double target = c.number("target_mean_speed_m_s", 0.0, 1e-6, 100.0);
    if (has_target) {
        VortexFieldParams unit = p;
        unit.velocity_scale = 1.0;
        const double mean = surface_mean_speed(unit);
        if (!(mean > 0.0))
            throw Error(ENV_ERROR, "config key 'target_mean_speed_m_s': the field has zero mean "
                                   "speed, nothing to calibrate");
        p.velocity_scale = target / mean;
    }
    return p;
}

} // namespace undertow::vortex
