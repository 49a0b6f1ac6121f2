// Tidal constituents by name: Doodson numbers for the astronomical argument
// V, and the nodal corrections f and u of the lunar node (Schureman 1958;
// the f, u series as tabulated by Pugh, "Tides, Surges and Mean Sea-Level",
// 1987, table 4.3).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace undertow::currents {

struct Constituent {
    std::string name;
    double speed_deg_per_hour; // from the Doodson numbers
    // V = d[0] τ + d[1] s + d[2] h + d[3] p + d[4] N' + d[5] p1 + phase_deg
    int doodson[6];
    double phase_deg;
};

const Constituent *find_constituent(const std::string &name);
std::vector<std::string> constituent_names();

// Astronomical argument V (deg) of a constituent at a UTC instant.
double astronomical_argument_deg(const Constituent &c, double unix_s);

// Nodal amplitude factor f and phase correction u (deg) at a UTC instant.
void nodal_correction(const Constituent &c, double unix_s, double &f, double &u_deg);

} // namespace undertow::currents
