// libundertow_vortex.so: configuration -> VortexField, and the entry points.
#include "undertow/sdk/plugin.hpp"
#include "undertow/vortex/vortex_config.hpp"
#include "undertow/vortex/vortex_field.hpp"

namespace {

class VortexModel final : public undertow::Model {
  public:
    explicit VortexModel(const undertow::vortex::VortexFieldParams &p) : field_(p) {}

    env_status current(double t, std::span<const double> xyz,
                       std::span<double> uvw) const override {
        field_.velocity(t, xyz, uvw);
        return ENV_OK;
    }
    env_status current_gradient(double t, std::span<const double> xyz,
                                std::span<double> grad) const override {
        field_.gradient(t, xyz, grad);
        return ENV_OK;
    }

  private:
    undertow::vortex::VortexField field_;
};

std::unique_ptr<undertow::Model> make_vortex(const undertow::Config &config,
                                             const undertow::Logger &log) {
    undertow::vortex::VortexFieldParams p = undertow::vortex::read_vortex_config(config);
    auto model = std::make_unique<VortexModel>(p);
    log.info("vortex field: seed " + std::to_string(p.seed) + ", " + std::to_string(p.layers) +
             " layers, velocity scale " + std::to_string(p.velocity_scale));
    return model;
}

} // namespace

UNDERTOW_PLUGIN(make_vortex, "undertow.vortex", "1.0.0",
                "layered Lamb-Oseen vortex field varying in space, depth and time",
                ENV_CAP_CURRENTS | ENV_CAP_CURRENT_GRADIENT)
