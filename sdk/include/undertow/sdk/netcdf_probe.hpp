// A NetCDF file made safe to open in this process. HDF5, under NetCDF-4,
// crashes on some damaged files (fuzz_database found bad frees in its
// link-table iteration), and whether it does depends on what the process
// read before: a probe in a fresh process can pass a file that then crashes
// the host. So HDF5 never reads a user's file here. A NetCDF-4 file is read
// by a helper program (undertow-netcdf-probe, beside the plugins), started
// with posix_spawn, that shares no memory and no locks with the host (a
// fork() of a process whose other threads hold HDF5's or the allocator's
// locks waits for ever), dies with it (PR_SET_PDEATHSIG) and is stopped
// after a time limit; it writes the file's content as a classic CDF-5 copy
// in a private folder, and this process opens the copy, whose header is
// checked like any classic file's. A classic file (CDF-1, -2, -5) is opened
// as it is.
//
// In the copy, a string variable (NC_STRING) of dimensions D is a character
// variable of dimensions D and "<name>_strlen"; string attributes are text.
#pragma once

#include <string>

namespace undertow {

class ContainedNetcdf {
  public:
    // Throws undertow::Error naming `path` when the helper crashed, failed,
    // ran past `seconds`, refused the file, or its values are more than a
    // copy may hold. A file without the HDF5 signature is not copied:
    // the caller's own open (and header check) says what it is.
    // `max_bytes`: what the copy's values may take (a reader that knows what
    // its files hold bounds it tighter; `holder` names that, "a hydrodynamic
    // database", for the refusal).
    explicit ContainedNetcdf(const std::string &path,
                             unsigned long long max_bytes = kCopyBytesDefault,
                             const std::string &holder = "", double seconds = 20.0);
    static constexpr unsigned long long kCopyBytesDefault = 2ull << 30;
    ~ContainedNetcdf(); // removes the copy and its folder
    ContainedNetcdf(const ContainedNetcdf &) = delete;
    ContainedNetcdf &operator=(const ContainedNetcdf &) = delete;

    // What to give nc_open: the path itself, or the copy.
    const std::string &open_path() const { return open_path_; }
    bool copied() const { return !folder_.empty(); }

  private:
    void remove_copy();
    std::string folder_, open_path_;
};

// True when the file holds the HDF5 signature where HDF5 looks for it (at 0,
// or after a user block of 512 bytes times a power of two): a NetCDF-4 file.
bool is_hdf5_file(const std::string &path);

// The helper's path, or "" when there is none (UNDERTOW_NETCDF_PROBE names
// none, and none is beside the calling library, in the install tree or in
// the build tree): then a NetCDF-4 file is refused, with that reason.
std::string netcdf_probe_program();

} // namespace undertow
