// A held-out part the user gives as a file of its own (undertow diagnose
// --heldout FILE): the model is fitted on one record and judged on the
// other. The two are joined into one record, the fitted part first, so that
// the diagnoses' split holds as it does for a fraction held out. Each part
// keeps its own order; the two may interleave in time (a storm held out of
// a season) or not (another deployment). Every problem is an
// undertow::Error naming both files.
#pragma once

#include <cstddef>

#include "records/current_record.hpp"
#include "records/wave_record.hpp"

namespace undertow::diagnose {

struct JoinedCurrentRecord {
    CurrentRecord rec; // the fitted samples, then the held-out ones
    size_t training = 0;
};

// The held-out times are put on the fitted record's clock (each file's
// epoch, when both state one); records that state different latitudes
// (beyond 0.01°) or only one of them an epoch or measurement errors are
// refused. The profiler's description is the fitted record's.
JoinedCurrentRecord join_heldout(const CurrentRecord &fit, const CurrentRecord &heldout);

// Rows of `fit` are the training part (part 0), those of `heldout` the
// held-out part (1). Both must be instrument records of one kind (two
// frequency tables, or two time series each read as one part); a solver's
// database is refused.
WaveRecord join_heldout(const WaveRecord &fit, const WaveRecord &heldout);

} // namespace undertow::diagnose
