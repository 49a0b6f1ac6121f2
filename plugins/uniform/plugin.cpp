// libundertow_uniform.so: configuration to UniformCurrent, and the entry points.
#include <algorithm>

#include "undertow/sdk/plugin.hpp"
#include "uniform_current.hpp"

namespace {

class UniformModel final : public undertow::Model {
  public:
    explicit UniformModel(std::array<double, 3> v) : current_(v) {}

    env_status current(double, std::span<const double> xyz, std::span<double> uvw) const override {
        current_.eval(xyz, uvw);
        return ENV_OK;
    }
    env_status current_gradient(double, std::span<const double>,
                                std::span<double> grad) const override {
        std::fill(grad.begin(), grad.end(), 0.0);
        return ENV_OK;
    }

  private:
    undertow::UniformCurrent current_;
};

std::unique_ptr<undertow::Model> make_uniform(const undertow::Config &config,
                                              const undertow::Logger &) {
    // Faster than 100 m/s is no ocean current; it is a unit mistake.
    std::vector<double> v = config.numbers("velocity", {0.0, 0.0, 0.0}, 3, -100.0, 100.0);
    return std::make_unique<UniformModel>(std::array<double, 3>{v[0], v[1], v[2]});
}

} // namespace

UNDERTOW_PLUGIN(make_uniform, "undertow.uniform", "1.0.0",
                "uniform current: one constant vector in world ENU",
                ENV_CAP_CURRENTS | ENV_CAP_CURRENT_GRADIENT)
