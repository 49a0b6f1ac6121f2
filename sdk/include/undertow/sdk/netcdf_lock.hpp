// The one lock of the process around the NetCDF C library, which is not
// thread-safe, across files too. Every plugin and tool that calls the library
// takes this lock; it lives in a shared library of its own
// (libundertow_netcdf_lock.so) so that the currents and waves plugins, each
// loaded RTLD_LOCAL with its own copy of the SDK, still share one lock.
#pragma once

#include <mutex>

namespace undertow {

// Recursive: a reader may hold two files open at once.
std::recursive_mutex &netcdf_mutex() noexcept;

} // namespace undertow
