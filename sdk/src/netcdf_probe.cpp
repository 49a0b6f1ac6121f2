#include "undertow/sdk/netcdf_probe.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "undertow/sdk/error.hpp"

extern char **environ;

namespace undertow {

namespace {

// The helper's exit codes (netcdf_probe_main.cpp) and its limit.
constexpr int kRead = 0, kRefused = 3, kTooLarge = 4;

bool executable(const std::string &path) {
    return !path.empty() && access(path.c_str(), X_OK) == 0;
}

// The folder of the library (or program) this code is linked into.
std::string own_folder() {
    Dl_info info{};
    if (!dladdr(reinterpret_cast<void *>(&netcdf_probe_program), &info) || !info.dli_fname)
        return "";
    // Through its real path: a library the loader opened as /proc/self/fd/N
    // (the loader keeps that descriptor open).
    char *real = realpath(info.dli_fname, nullptr);
    std::string file = real ? real : info.dli_fname;
    std::free(real);
    const size_t slash = file.rfind('/');
    return slash == std::string::npos ? "." : file.substr(0, slash);
}

// Runs the helper on `path`, writing `copy`; its exit code. Throws when it
// dies of a signal or runs past `seconds`.
int run_helper(const std::string &program, const std::string &path, const std::string &copy,
               unsigned long long max_bytes, double seconds) {
    const std::string parent = std::to_string(getpid());
    const std::string limit = std::to_string(max_bytes);
    std::vector<char *> argv = {
        const_cast<char *>(program.c_str()), const_cast<char *>(path.c_str()),
        const_cast<char *>(copy.c_str()),    const_cast<char *>(limit.c_str()),
        const_cast<char *>(parent.c_str()),  nullptr};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
    // The helper's fatal signals at their defaults, whatever the host set.
    posix_spawnattr_t attr;
    posix_spawnattr_init(&attr);
    sigset_t defaults;
    sigemptyset(&defaults);
    for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL, SIGPIPE}) sigaddset(&defaults, sig);
    posix_spawnattr_setsigdefault(&attr, &defaults);
    sigset_t none;
    sigemptyset(&none);
    posix_spawnattr_setsigmask(&attr, &none);
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
    pid_t pid = -1;
    const int err = posix_spawn(&pid, program.c_str(), &actions, &attr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attr);
    if (err != 0)
        throw Error(ENV_ERROR, path + ": cannot start the NetCDF reading helper " + program + ": " +
                                   std::strerror(err));
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (true) {
        const pid_t r = waitpid(pid, &status, WNOHANG);
        if (r == pid) break;
        if (r < 0)
            throw Error(ENV_ERROR, path + ": the NetCDF reading helper was reaped by another "
                                          "handler (a host's SIGCHLD handler?): no verdict");
        if (std::chrono::steady_clock::now() > end) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            throw Error(ENV_ERROR, path + ": the NetCDF library took over " +
                                       std::to_string(static_cast<int>(seconds)) +
                                       " s to read it in a helper process; nothing was loaded");
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    if (WIFSIGNALED(status))
        throw Error(ENV_ERROR, path + ": the NetCDF/HDF5 library crashed reading it (" +
                                   strsignal(WTERMSIG(status)) +
                                   ", in a helper process): the file is damaged; nothing was "
                                   "loaded");
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace

std::string netcdf_probe_program() {
    if (const char *env = std::getenv("UNDERTOW_NETCDF_PROBE"); env && *env)
        return executable(env) ? env : "";
    const std::string beside = own_folder() + "/undertow-netcdf-probe";
    if (executable(beside)) return beside;
        // A tool linked statically (mesh2forces, diagnose) has no plugin folder
        // beside it: the install and build trees' places.
#ifdef UNDERTOW_NETCDF_PROBE_INSTALL_PATH
    if (executable(UNDERTOW_NETCDF_PROBE_INSTALL_PATH)) return UNDERTOW_NETCDF_PROBE_INSTALL_PATH;
#endif
#ifdef UNDERTOW_NETCDF_PROBE_BUILD_PATH
    if (executable(UNDERTOW_NETCDF_PROBE_BUILD_PATH)) return UNDERTOW_NETCDF_PROBE_BUILD_PATH;
#endif
    return "";
}

bool is_hdf5_file(const std::string &path) {
    const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) return false;
    // HDF5's superblock is at 0, or after a user block of 512, 1024, 2048 ...
    // bytes; HDF5 looks at each of these places.
    static const unsigned char kSignature[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
    bool found = false;
    for (off_t at = 0; !found && at <= (off_t{1} << 30); at = at ? 2 * at : 512) {
        unsigned char head[8] = {};
        if (pread(fd, head, sizeof head, at) != 8) break;
        found = std::memcmp(head, kSignature, 8) == 0;
    }
    close(fd);
    return found;
}

ContainedNetcdf::ContainedNetcdf(const std::string &path, unsigned long long max_bytes,
                                 const std::string &holder, double seconds)
    : open_path_(path) {
    if (!is_hdf5_file(path)) return; // classic, or not NetCDF: opened as it is
    const std::string program = netcdf_probe_program();
    if (program.empty())
        throw Error(ENV_ERROR, path + ": a NetCDF-4 file, and the helper that reads one outside "
                                      "this process (undertow-netcdf-probe) is not installed "
                                      "beside the plugins: not read");
    const char *tmp = std::getenv("TMPDIR");
    std::string folder = std::string(tmp && *tmp ? tmp : "/tmp") + "/undertow-netcdf-XXXXXX";
    if (!mkdtemp(folder.data()))
        throw Error(ENV_ERROR, path + ": cannot make a private folder for its copy (" +
                                   std::strerror(errno) + ")");
    folder_ = folder;
    const std::string copy = folder_ + "/copy.nc";
    try {
        const int code = run_helper(program, path, copy, max_bytes, seconds);
        // Not opened here either: HDF5 would read it in this process.
        if (code == kRefused)
            throw Error(ENV_ERROR, path + ": not a NetCDF file (it starts as an HDF5 file, and "
                                          "the NetCDF library refused to open it, in a helper "
                                          "process)");
        if (code == kTooLarge)
            throw Error(ENV_ERROR,
                        path + ": a NetCDF-4 file whose values take more than " +
                            std::to_string(max_bytes) + " bytes: " +
                            (holder.empty() ? std::string("too large to read safely (nccopy -k "
                                                          "cdf5 makes a classic copy, which is "
                                                          "read as it is)")
                                            : "too large for " + holder) +
                            "; nothing was loaded");
        if (code != kRead)
            throw Error(ENV_ERROR, path + ": the NetCDF/HDF5 library failed reading it (exit " +
                                       std::to_string(code) +
                                       ", in a helper process): the file is damaged; nothing "
                                       "was loaded");
    } catch (...) {
        remove_copy();
        throw;
    }
    open_path_ = copy;
}

ContainedNetcdf::~ContainedNetcdf() { remove_copy(); }

void ContainedNetcdf::remove_copy() {
    if (folder_.empty()) return;
    unlink((folder_ + "/copy.nc").c_str());
    rmdir(folder_.c_str());
    folder_.clear();
}

} // namespace undertow
