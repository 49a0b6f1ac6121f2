// What diagnose reads at most, checked while reading, before memory grows
// with the file: a 10^7-row CSV took 400 s and 3.4 GB, and a sparse NetCDF
// ended in std::bad_alloc. docs/hardening.md lists them with the other
// limits.
#pragma once

#include <cstddef>

namespace undertow::diagnose {

// Rows of a CSV record (each kept as text until it is read, a few hundred
// bytes a row) and measurements taken from a NetCDF grid. A year of one-minute
// samples is 525 600.
inline constexpr size_t kRecordRowsMax = 1'000'000;
// Cells of a NetCDF grid looked at, masked or not (times x depths x rows x
// columns): each is read from the file even when it holds no measurement.
inline constexpr size_t kRecordCellsMax = 250'000'000;

// What a measurement of the ocean can be; beyond it a value is the file's
// mistake, and is named as the file's, not as the model's it would make.
// The fastest tidal races run at about 8 m/s.
inline constexpr double kCurrentSpeedMax = 20.0;
// Below the surface (z up, 0 at the surface) and above the deepest trench.
inline constexpr double kRecordZMin = -11'500.0;
inline constexpr double kRecordZMax = 0.0;

} // namespace undertow::diagnose
