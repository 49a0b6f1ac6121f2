// libundertow_currents.so: a list of sources (data and analytical) summed
// behind env_current_eval.
#include "undertow/sdk/plugin.hpp"
#include "currents_config.hpp"

namespace {

class CurrentsModel final : public undertow::Model {
  public:
    explicit CurrentsModel(undertow::currents::BuiltModel m) : m_(std::move(m)) {}

    env_status current(double t, std::span<const double> xyz,
                       std::span<double> uvw) const override {
        std::vector<uint8_t> valid(xyz.size() / 3);
        m_.current->eval(t, xyz, uvw, valid);
        if (!m_.sensor.exact())
            for (size_t i = 0; i < valid.size(); ++i) m_.sensor.apply(uvw[3 * i], uvw[3 * i + 1]);
        size_t bad = 0, first = 0;
        for (size_t i = 0; i < valid.size(); ++i)
            if (!valid[i] && bad++ == 0) first = i;
        if (bad == 0) return ENV_OK;
        undertow::report(std::to_string(bad) + " of " + std::to_string(valid.size()) +
                         " points have no data (outside a grid or its record, masked, or below the "
                         "sea floor; first at index " +
                         std::to_string(first) + "); their output is NaN");
        return ENV_DISCARD;
    }

  private:
    undertow::currents::BuiltModel m_;
};

std::unique_ptr<undertow::Model> make_currents(const undertow::Config &config,
                                               const undertow::Logger &log) {
    undertow::currents::BuiltModel m = undertow::currents::build_currents(config);
    for (const std::string &n : m.notes) log.info(n);
    log.info("currents: " + m.current->describe());
    return std::make_unique<CurrentsModel>(std::move(m));
}

} // namespace

UNDERTOW_PLUGIN(make_currents, "undertow.currents", "1.0.0",
                "composed currents: gridded data (NetCDF, CSV), tides, stations, vortices, noise",
                ENV_CAP_CURRENTS)
