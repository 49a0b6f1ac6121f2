// The helper process that reads a NetCDF file before a plugin does
// (netcdf_probe.hpp): its verdicts, with real processes standing in for a
// library that crashes, fails or hangs, and with a host thread inside HDF5
// the whole time, which a fork()ed reader waited on for ever.
#include <gtest/gtest.h>
#include <netcdf.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "undertow/sdk/error.hpp"
#include "undertow/sdk/netcdf_lock.hpp"
#include "undertow/sdk/netcdf_probe.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kDatabase = std::string(UNDERTOW_SHARED_BEM) + "/remus_d2_capytaine.nc";

std::string error_of(const std::string &path, double seconds = 20.0) {
    try {
        undertow::probe_netcdf_file(path, seconds);
    } catch (const undertow::Error &e) {
        return e.what();
    }
    return "";
}

// A stand-in helper: a shell script that does `body`.
class FakeHelper {
  public:
    explicit FakeHelper(const std::string &body) {
        path_ = (fs::temp_directory_path() / ("undertow-fake-probe-" + std::to_string(getpid()) +
                                              "-" + std::to_string(counter_++)))
                    .string();
        std::ofstream(path_) << "#!/bin/sh\n" << body << "\n";
        chmod(path_.c_str(), 0700);
        setenv("UNDERTOW_NETCDF_PROBE", path_.c_str(), 1);
    }
    ~FakeHelper() {
        unsetenv("UNDERTOW_NETCDF_PROBE");
        fs::remove(path_);
    }

  private:
    std::string path_;
    static inline int counter_ = 0;
};

} // namespace

TEST(NetcdfProbe, TheRealHelperReadsARealDatabase) {
    ASSERT_FALSE(undertow::netcdf_probe_program().empty())
        << "the helper is built beside the plugins";
    EXPECT_EQ(error_of(kDatabase), "");
    // A file the library refuses is the caller's to name: no verdict here.
    const std::string text = (fs::temp_directory_path() / "undertow-probe-not-netcdf.nc").string();
    std::ofstream(text) << "not a NetCDF file\n";
    EXPECT_EQ(error_of(text), "");
    fs::remove(text);
}

TEST(NetcdfProbe, ACrashFailureOrHangIsAnErrorNamingTheFile) {
    {
        FakeHelper crash("kill -SEGV $$");
        const std::string e = error_of("damaged.nc");
        EXPECT_NE(e.find("damaged.nc: the NetCDF/HDF5 library crashed"), std::string::npos) << e;
    }
    {
        FakeHelper fail("exit 77");
        const std::string e = error_of("other.nc");
        EXPECT_NE(e.find("failed reading it (exit 77"), std::string::npos) << e;
    }
    {
        FakeHelper hang("exec sleep 30");
        const auto start = std::chrono::steady_clock::now();
        const std::string e = error_of("stuck.nc", 0.5);
        EXPECT_NE(e.find("stuck.nc: the NetCDF library took over 0 s"), std::string::npos) << e;
        EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
    }
    {
        FakeHelper fine("exit 0");
        EXPECT_EQ(error_of("fine.nc"), "");
    }
}

TEST(NetcdfProbe, AHostThreadInsideHdf5DoesNotStallTheReader) {
    // Another thread of the host opens and closes a NetCDF-4 file without
    // pause, so that HDF5's own lock is held most of the time. A forked
    // child inherits that lock held by a thread it does not have, and waited
    // for ever (20 s, then "damaged?"); a spawned helper has its own HDF5.
    std::atomic<bool> stop{false};
    std::thread host([&] {
        while (!stop) {
            int id = -1;
            if (nc_open(kDatabase.c_str(), NC_NOWRITE, &id) == NC_NOERR) {
                int n = 0;
                nc_inq_nvars(id, &n);
                nc_close(id);
            }
        }
    });
    for (int i = 0; i < 5; ++i) {
        const auto start = std::chrono::steady_clock::now();
        EXPECT_EQ(error_of(kDatabase, 10.0), "") << "round " << i;
        EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(8));
    }
    stop = true;
    host.join();
}
