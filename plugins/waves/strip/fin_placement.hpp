// Fins found on the mesh: each appendage part's contours give where its lift
// acts (the centroid of its swept volume) and the direction it lifts in (the
// thin direction of its cross-section).
#pragma once

#include <vector>

#include "undertow/waves/section_slicer.hpp"
#include "undertow/waves/strip_model.hpp"

namespace undertow::waves {

// One Fin per appendage part that the planes cut, with the given planform
// area and lift slope (the mesh does not know them: a fin's lift depends on
// its planform and aspect ratio, not on its section).
std::vector<Fin> fins_from_sections(const SlicedBody &body, double area, double lift_slope);

} // namespace undertow::waves
