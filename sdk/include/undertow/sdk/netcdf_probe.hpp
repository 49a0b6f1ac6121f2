// A NetCDF file read first by a helper process, so that a crash of the
// library on a damaged file (HDF5, under NetCDF-4, has bad frees in its
// link-table iteration, found by fuzz_database) cannot take the host down.
//
// The helper (undertow-netcdf-probe, beside the plugins) is started with
// posix_spawn: a fresh program that shares no memory and no locks with the
// host, unlike a fork() of a process whose other threads may hold HDF5's or
// the allocator's locks (the child then waits for ever). It opens the file
// and reads every dimension, attribute and variable, and dies with the host
// (PR_SET_PDEATHSIG).
#pragma once

#include <string>

namespace undertow {

// Returns when the helper read the file, or refused it as an ordinary error
// (the caller's own read then says why). Throws undertow::Error (ENV_ERROR)
// naming `path` when the helper crashed, failed or ran past `seconds`.
// Without a helper to run (UNDERTOW_NETCDF_PROBE names none, and none is
// beside the calling library, in the install tree or in the build tree) it
// returns at once and
// the caller reads the file unprotected.
void probe_netcdf_file(const std::string &path, double seconds = 20.0);

// The helper's path, or "" when there is none.
std::string netcdf_probe_program();

} // namespace undertow
