// A GridReader over a CF-style NetCDF file, read with the NetCDF C library.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "undertow/currents/geodesy.hpp"
#include "undertow/currents/gridded_current.hpp"
#include "undertow/sdk/netcdf_probe.hpp"

namespace undertow::currents {

struct NetcdfGridOptions {
    std::string path;
    // Variable names that override the search (empty: search).
    std::string u, v, w, lon, lat, depth, time;
    std::optional<LocalTangentPlane> origin; // default: the grid's centre
    double epoch_unix_s = 0.0;               // model t = 0
};

// A velocity variable of the file: how it was found, and how its stored
// numbers become m/s.
struct NetcdfVariable {
    int id = -1;
    std::string name, found_by;
    double scale = 1.0, offset = 0.0, unit_scale = 1.0;
    std::optional<double> fill, missing, valid_min, valid_max;
};

class NetcdfGridReader final : public GridReader {
  public:
    // Throws undertow::Error naming the file and the problem.
    explicit NetcdfGridReader(const NetcdfGridOptions &options);
    ~NetcdfGridReader() override;

    const GridAxes &axes() const override { return axes_; }
    GridSlice read_slice(size_t time_index) const override;
    std::string describe() const override { return description_; }

    const LocalTangentPlane &origin() const { return origin_; }
    double first_time_unix_s() const { return first_time_unix_; }

    // Finds a file's first time without keeping it open (for a default epoch).
    static std::optional<double> first_time(const std::string &path);

  private:
    using Var = NetcdfVariable;
    void read_var(const Var &v, size_t it, std::vector<float> &out) const;

    std::string path_;
    // What is opened: the file, or its classic copy when it is NetCDF-4
    // (undertow/sdk/netcdf_probe.hpp).
    std::unique_ptr<ContainedNetcdf> contained_;
    int ncid_ = -1;
    Var u_, v_, w_;
    int ndims_ = 0;
    bool has_time_dim_ = false, has_depth_dim_ = false;
    bool flip_lat_ = false, flip_lon_ = false, flip_depth_ = false;
    size_t nx_ = 0, ny_ = 0, nz_ = 1, nt_ = 1;
    GridAxes axes_;
    LocalTangentPlane origin_;
    double first_time_unix_ = 0.0;
    std::string description_;
};

} // namespace undertow::currents
