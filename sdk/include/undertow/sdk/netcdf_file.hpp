// A NetCDF file opened read-only for the readers that need the NetCDF C
// library's own API (a BEM database, an ADCP's profiles): the classic
// header is checked before the library trusts it (netcdf_header_check),
// the file closes itself, and every failure is an undertow::Error naming
// the file and the variable. The process's NetCDF lock (netcdf_lock.hpp) is
// held from before the file opens until it closes. A NetCDF-4 file is read
// through its classic copy (netcdf_probe.hpp): HDF5 never runs here.
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include "undertow/sdk/netcdf_probe.hpp"

namespace undertow {

class NetcdfFile {
  public:
    // A NetCDF-4 file's copy is bounded by max_copy_bytes (netcdf_probe.hpp).
    explicit NetcdfFile(std::string path,
                        unsigned long long max_copy_bytes = ContainedNetcdf::kCopyBytesDefault,
                        const std::string &holder = "");
    ~NetcdfFile();
    NetcdfFile(const NetcdfFile &) = delete;
    NetcdfFile &operator=(const NetcdfFile &) = delete;

    // "FILE: variable VAR: WHAT" (or "FILE: WHAT" for an empty var).
    [[noreturn]] void fail(const std::string &var, const std::string &what) const;
    bool has(const std::string &var) const;
    int var(const std::string &name) const; // its id; fails when missing
    std::vector<std::string> dims(const std::string &var) const;
    size_t dim_length(const std::string &dim) const; // fails when missing
    // A text attribute (NC_CHAR under 4 kB, or one NC_STRING) of a variable,
    // or of the file for an empty var; "" when absent or of another type.
    std::string text_attribute(const std::string &var, const std::string &att) const;
    int id() const { return id_; }
    const std::string &path() const { return path_; }

  private:
    std::unique_lock<std::recursive_mutex> lock_;
    std::string path_;
    ContainedNetcdf contained_;
    int id_ = -1;
};

} // namespace undertow
