// NetCDF-4 files read outside the process (netcdf_probe.hpp): the helper's
// classic copy holds what the file holds, HDF5 never runs here, and the
// helper's crash, failure or hang is an error naming the file, with real
// processes standing in for a library that crashes, fails or hangs, and
// with a host thread inside HDF5 the whole time, which a fork()ed reader
// waited on for ever.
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
#include <vector>

#include "undertow/sdk/error.hpp"
#include "undertow/sdk/netcdf_probe.hpp"

namespace fs = std::filesystem;

namespace {

const std::string kDatabase = std::string(UNDERTOW_SHARED_BEM) + "/remus_d2_capytaine.nc";

std::string error_of(const std::string &path, double seconds = 20.0) {
    try {
        undertow::ContainedNetcdf c(path, undertow::ContainedNetcdf::kCopyBytesDefault, "",
                                    seconds);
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

std::vector<double> added_mass_of(const std::string &path) {
    int id = -1, v = -1;
    EXPECT_EQ(nc_open(path.c_str(), NC_NOWRITE, &id), NC_NOERR) << path;
    EXPECT_EQ(nc_inq_varid(id, "added_mass", &v), NC_NOERR);
    int nd = 0;
    nc_inq_varndims(id, v, &nd);
    std::vector<int> dims(static_cast<size_t>(nd));
    nc_inq_vardimid(id, v, dims.data());
    size_t n = 1;
    for (int d : dims) {
        size_t len = 0;
        nc_inq_dimlen(id, d, &len);
        n *= len;
    }
    std::vector<double> a(n);
    nc_get_var_double(id, v, a.data());
    nc_close(id);
    return a;
}

} // namespace

TEST(NetcdfProbe, TheClassicCopyHoldsWhatTheFileHolds) {
    ASSERT_FALSE(undertow::netcdf_probe_program().empty()) << "built beside the plugins";
    ASSERT_TRUE(undertow::is_hdf5_file(kDatabase));
    std::string folder;
    {
        const undertow::ContainedNetcdf c(kDatabase);
        ASSERT_TRUE(c.copied());
        folder = fs::path(c.open_path()).parent_path().string();
        EXPECT_EQ((fs::status(folder).permissions() & fs::perms::all), fs::perms::owner_all);
        char head[4] = {};
        std::ifstream(c.open_path(), std::ios::binary).read(head, 4);
        EXPECT_EQ(std::string(head, 3), "CDF");
        EXPECT_EQ(head[3], 5);
        EXPECT_EQ(added_mass_of(c.open_path()), added_mass_of(kDatabase));
        // The dofs' names, strings in the file, are characters in the copy.
        int id = -1, v = -1;
        ASSERT_EQ(nc_open(c.open_path().c_str(), NC_NOWRITE, &id), NC_NOERR);
        ASSERT_EQ(nc_inq_varid(id, "influenced_dof", &v), NC_NOERR);
        nc_type type = 0;
        nc_inq_vartype(id, v, &type);
        EXPECT_EQ(type, NC_CHAR);
        nc_close(id);
    }
    EXPECT_FALSE(fs::exists(folder)) << "the copy outlived its reader";
    // A file that is not HDF5 is opened as it is, for its own checks.
    const std::string text = (fs::temp_directory_path() / "undertow-probe-not-netcdf.nc").string();
    std::ofstream(text) << "not a NetCDF file\n";
    {
        const undertow::ContainedNetcdf c(text);
        EXPECT_FALSE(c.copied());
        EXPECT_EQ(c.open_path(), text);
    }
    fs::remove(text);
}

TEST(NetcdfProbe, AnHdf5FileWithAUserBlockIsOneToo) {
    // HDF5 finds its superblock after a user block of 512 bytes times a power
    // of two: such a file must not reach HDF5 in this process either.
    const std::string blocked = (fs::temp_directory_path() / "undertow-userblock.nc").string();
    {
        std::ofstream out(blocked, std::ios::binary);
        out << std::string(1024, '\0') << std::ifstream(kDatabase, std::ios::binary).rdbuf();
    }
    EXPECT_TRUE(undertow::is_hdf5_file(blocked));
    std::ofstream(blocked, std::ios::binary) << std::string(700, '\0') << "\x89HDF\r\n\x1a\n";
    EXPECT_FALSE(undertow::is_hdf5_file(blocked)); // 700 is no place HDF5 looks
    fs::remove(blocked);
}

TEST(NetcdfProbe, ACrashFailureOrHangIsAnErrorNamingTheFile) {
    const std::string db = kDatabase;
    {
        FakeHelper crash("kill -SEGV $$");
        const std::string e = error_of(db);
        EXPECT_NE(e.find(db + ": the NetCDF/HDF5 library crashed"), std::string::npos) << e;
    }
    {
        FakeHelper fail("exit 77");
        const std::string e = error_of(db);
        EXPECT_NE(e.find("failed reading it (exit 77"), std::string::npos) << e;
    }
    {
        FakeHelper refused("exit 3");
        const std::string e = error_of(db);
        EXPECT_NE(e.find("not a NetCDF file"), std::string::npos) << e;
    }
    {
        FakeHelper hang("exec sleep 30");
        const auto start = std::chrono::steady_clock::now();
        const std::string e = error_of(db, 0.5);
        EXPECT_NE(e.find(db + ": the NetCDF library took over 0 s"), std::string::npos) << e;
        EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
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
