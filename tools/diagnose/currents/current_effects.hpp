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
//   depth_profile         a mean (U, V) (h / h_ref)^α with height h above the
//                         sea floor (a bottom boundary layer), when the floor
//                         is known (a bottom-mounted profiler)
//   baseline_scale        the baseline's own sources times s >= 0 (their
//                         weights), their training mean kept by a uniform
//                         source: s = 0 says the baseline only adds error
//   compass_offset        the instrument's velocity turned by a constant angle
//   speed_gain            and scaled by a constant
//   channel_bias          and offset per channel: in one record the same as a
//                         mean flow, and said so when both are candidates
// The last three are the plugin's `sensor` block; they act on everything the
// model predicts, so they are fitted against the whole prediction.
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
    nlohmann::json source; // a currents plugin "sources" entry, or an array of them (null: none)
    nlohmann::json sensor; // keys of the plugin's "sensor" block (null: none)
    double baseline_scale = 1; // what the baseline's source weights are multiplied by
    int parameter_count = 0;
    std::vector<double> du, dv; // prediction at every sample
    std::string evidence;
};

// How the effects are fitted, where a user may choose.
struct EffectFitOptions {
    // The tide by iteratively reweighted least squares (UTide's "robust"),
    // so that spikes (a fouled beam, a bad ping) do not pull every
    // constituent; the held-out judgement stays the RMS.
    bool robust_tide = false;
};

std::vector<std::string> current_effect_names();

// "model_term", or "sensor" for an effect of the instrument.
std::string current_effect_kind(const std::string &name);

// Fits `name` on the first n_train samples of the residual (ru, rv) and
// predicts it everywhere: du, dv is what it adds to the model. (bu, bv) is
// the baseline alone at every sample, for baseline_scale. std::nullopt with
// `why` set when the record cannot carry the effect (too few samples, no
// depth span).
std::optional<FittedEffect> fit_current_effect(const std::string &name, const CurrentRecord &rec,
                                               const std::vector<double> &ru,
                                               const std::vector<double> &rv, size_t n_train,
                                               std::string &why, const std::vector<double> &bu = {},
                                               const std::vector<double> &bv = {},
                                               const EffectFitOptions &options = {});

} // namespace undertow::diagnose
