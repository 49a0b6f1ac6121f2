// A tide's constituents as a tidal analyst reads them: one row per
// constituent, largest first, the current ellipse with its 95 % intervals
// and SNR in UTide's conventions and units (cm/s, degrees), so that the
// table can be set beside UTide's (docs/diagnose.md, "Side by side with
// UTide").
#pragma once

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

namespace undertow::diagnose {

// `parameters`: a `tide` effect's (its "ellipses" and "phases"); nothing is
// written without ellipses. `heading` titles the table.
void write_constituent_table(std::ostream &md, const std::string &heading,
                             const nlohmann::json &parameters);

} // namespace undertow::diagnose
