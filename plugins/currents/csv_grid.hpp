// gz-sim EnvironmentPreload-style CSV as a GridReader: a header row, then one
// row per grid node and time with the velocity there. The nodes must form a
// rectilinear lattice in x, y and z (world ENU, m) and time; a node that is
// absent is masked. Small enough files are held in memory whole.
#pragma once

#include <string>

#include "undertow/currents/gridded_current.hpp"

namespace undertow::currents {

struct CsvColumns {
    // Column names; empty means "look for the usual names".
    std::string time, x, y, z, u, v, w;
};

class CsvGridReader final : public GridReader {
  public:
    CsvGridReader(const std::string &path, const CsvColumns &columns, double time_offset_s);
    const GridAxes &axes() const override { return axes_; }
    GridSlice read_slice(size_t time_index) const override { return slices_.at(time_index); }
    std::string describe() const override { return description_; }

  private:
    GridAxes axes_;
    std::vector<GridSlice> slices_;
    std::string description_;
};

} // namespace undertow::currents
