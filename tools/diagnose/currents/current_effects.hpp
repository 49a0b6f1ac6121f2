// The candidate effects undertow diagnose tries on a current record's
// residual. Each is a real term of the currents plugin: fitting it gives
// both its prediction and the source entry that makes the plugin compute it.
//
//   tide                  a mean plus the constituents the training span
//                         resolves (Rayleigh), fitted by least squares
//   mean_flow             a constant (u, v)
//   inertial_oscillation  A e^{-i(f t - φ)}: clockwise in the north, f fitted,
//                         with the latitude it implies
//   vertical_shear        (du/dz, dv/dz) z, when the record spans depth
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "records/current_record.hpp"

namespace undertow::diagnose {

struct FittedEffect {
    std::string effect;
    nlohmann::json parameters; // names with units
    nlohmann::json source;     // a currents plugin "sources" entry
    int parameter_count = 0;
    std::vector<double> du, dv; // prediction at every sample
    std::string evidence;
};

std::vector<std::string> current_effect_names();

// Fits `name` on the first n_train samples of the residual (ru, rv) and
// predicts it everywhere. std::nullopt with `why` set when the record cannot
// carry the effect (too few samples, no depth span).
std::optional<FittedEffect> fit_current_effect(const std::string &name, const CurrentRecord &rec,
                                               const std::vector<double> &ru,
                                               const std::vector<double> &rv, size_t n_train,
                                               std::string &why);

} // namespace undertow::diagnose
