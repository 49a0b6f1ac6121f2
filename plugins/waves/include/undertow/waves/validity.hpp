// Where strip theory stops holding, said in words: a body that is not
// slender, a body near the surface or the bottom, a section that is not
// small against the wavelength.
#pragma once

#include <cmath>

#include <string>
#include <vector>

#include "undertow/waves/mean_wave_load.hpp"
#include "undertow/waves/strip_model.hpp"

namespace undertow::waves {

struct ValidityLimits {
    double slender_ratio = 3.0;   // length over equivalent diameter below this: not slender
    double clearance_radii = 2.0; // surface or bottom closer than this many section radii
    double kr_max = 0.5;          // k r above this: the section is not small
    double cross_check = 0.02;    // strips against the whole mesh: relative gap allowed
};

// Warnings that hold for the body whatever the sea: "not slender", and the
// cross-check below.
std::vector<std::string> body_warnings(const StripModel &m, const ValidityLimits &l);

// The strips' Froude-Krylov sway and heave against the whole mesh's pressure
// integral, which on a closed body give the same load: a gap over
// `cross_check` says the sections do not describe the mesh, and names the
// strips whose area departs from the mesh's volume between their planes.
std::vector<std::string> cross_check_warnings(const StripModel &m, const ValidityLimits &l);

// Said whenever the deep-water free-surface coefficients serve finite depth.
std::vector<std::string> coefficient_warnings(const StripModel &m, bool deep_free_surface);

// Warnings for the body origin at depth `submergence` (m, positive down) in
// waves up to wave number k_max (1/m). Empty when all is well.
// `tabulated_at`: the depth the loads were computed for when it is not
// `submergence` (the time-domain table's nominal depth); NaN when they are.
std::vector<std::string> condition_warnings(const StripModel &m, const ValidityLimits &l,
                                            double submergence, double k_max,
                                            double tabulated_at = NAN);

// What a mean second-order load of this solver leaves out: the free surface
// in the scattered flow (finite depth, or free_surface_3d off), forward speed
// (`speed` m/s not zero), or a solve that did not converge.
std::vector<std::string> mean_load_warnings(const MeanLoadReport &r, const Water &water,
                                            double speed);

std::string join_warnings(const std::vector<std::string> &w);

} // namespace undertow::waves
