// A walk over a classic NetCDF header (CDF-1, CDF-2, CDF-5) before the
// NetCDF C library opens the file. The library trusts the header's counts
// and allocates by them (fuzzing found a 14 GB request from a 475-byte
// file); here every count is checked against the bytes that remain. Files
// in the HDF5-based NetCDF-4 format are left to the library.
#pragma once

#include <string>

namespace undertow {

// False, with the reason, when the header cannot be that of a valid file.
bool check_classic_netcdf_header(const std::string &path, std::string &why);

} // namespace undertow
