// Running a library that may crash on damaged input where its crash cannot
// take the host down. HDF5, under NetCDF-4, crashes on some damaged files
// (fuzz_database found a bad free in its link-table iteration); it is
// Debian's library and cannot be fixed here.
#pragma once

#include <functional>
#include <string>

namespace undertow::waves {

// Runs `attempt` in a forked child first. When the child dies of a signal
// or runs past `seconds`, throws undertow::Error (ENV_ERROR) with `what`
// and the reason; otherwise runs `attempt` here and returns. The child only
// calls the library and _exit()s: glibc keeps malloc usable after fork, and
// the NetCDF library is not thread-safe, so no other thread may be inside
// it meanwhile (the plugin never calls it concurrently). An allocator that
// is not fork-safe can stall the child: ASan's did, once an Embree worker
// thread existed in the process; the time limit then turns the stall into
// an error after `seconds`, not a hang.
void run_crash_contained(const std::function<void()> &attempt, const std::string &what,
                         double seconds = 20.0);

} // namespace undertow::waves
