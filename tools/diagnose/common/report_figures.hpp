// The figure conventions both diagnoses' reports share, so that a reader
// learns them once: the measurement in grey, the baseline model in orange,
// the extended model in blue, the start of the held-out part in red.
#pragma once

#include <string>
#include <vector>

#include "render/figure.hpp"

namespace undertow::diagnose {

inline constexpr render::Color kMeasuredColor = render::kGrey;
inline constexpr render::Color kBaselineColor = render::kOrange;
inline constexpr render::Color kExtendedColor = render::kBlue;
inline constexpr render::Color kHeldOutColor = render::kRed;

// The legend of a measured-against-simulated panel, drawn with the marks the
// panel uses.
inline std::vector<render::LegendEntry>
measured_and_models_legend(render::Mark measured = render::Mark::Line,
                           render::Mark models = render::Mark::Line) {
    return {{"measured", kMeasuredColor, measured},
            {"baseline model", kBaselineColor, models},
            {"extended model", kExtendedColor, models}};
}

} // namespace undertow::diagnose
