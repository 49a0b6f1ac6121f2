#include "undertow/sdk/netcdf_probe.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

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

constexpr int kRead = 0, kRefused = 3; // the helper's exit codes (netcdf_probe_main.cpp)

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

} // namespace

std::string netcdf_probe_program() {
    if (const char *env = std::getenv("UNDERTOW_NETCDF_PROBE"); env && *env)
        return executable(env) ? env : "";
    const std::string beside = own_folder() + "/undertow-netcdf-probe";
    if (executable(beside)) return beside;
        // A plugin that libundertow opened through /proc/self/fd/N has no
        // folder of its own by then: the install and build trees' places.
#ifdef UNDERTOW_NETCDF_PROBE_INSTALL_PATH
    if (executable(UNDERTOW_NETCDF_PROBE_INSTALL_PATH)) return UNDERTOW_NETCDF_PROBE_INSTALL_PATH;
#endif
#ifdef UNDERTOW_NETCDF_PROBE_BUILD_PATH
    if (executable(UNDERTOW_NETCDF_PROBE_BUILD_PATH)) return UNDERTOW_NETCDF_PROBE_BUILD_PATH;
#endif
    return "";
}

void probe_netcdf_file(const std::string &path, double seconds) {
    const std::string program = netcdf_probe_program();
    if (program.empty()) return;
    const std::string parent = std::to_string(getpid());
    std::vector<char *> argv = {const_cast<char *>(program.c_str()),
                                const_cast<char *>(path.c_str()),
                                const_cast<char *>(parent.c_str()), nullptr};
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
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
        if (r < 0) return; // reaped elsewhere (a host's SIGCHLD handler): no verdict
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
    if (WIFEXITED(status) && WEXITSTATUS(status) != kRead && WEXITSTATUS(status) != kRefused)
        throw Error(ENV_ERROR, path + ": the NetCDF/HDF5 library failed reading it (exit " +
                                   std::to_string(WEXITSTATUS(status)) +
                                   ", in a helper process): the file is damaged; nothing was "
                                   "loaded");
}

} // namespace undertow
