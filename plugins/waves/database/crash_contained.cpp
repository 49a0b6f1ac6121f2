#include "database/crash_contained.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <thread>

#include "undertow/sdk/error.hpp"

namespace undertow::waves {

void run_crash_contained(const std::function<void()> &attempt, const std::string &what,
                         double seconds) {
    // The child says how it ended by its exit code alone: anything else (a
    // signal, or a sanitizer's or fuzzer's own exit code) is a crash. Its
    // fatal signals go back to their defaults so that no handler inherited
    // from a host or a fuzzer mistakes the child's death for its own.
    constexpr int kRead = 0, kRefused = 3;
    const pid_t pid = fork();
    if (pid == 0) {
        for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL}) signal(sig, SIG_DFL);
        int code = kRead;
        try {
            attempt();
        } catch (...) {
            code = kRefused; // an ordinary error: the parent's own run reports it
        }
        _exit(code);
    }
    if (pid > 0) {
        const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        int status = 0;
        while (true) {
            const pid_t r = waitpid(pid, &status, WNOHANG);
            if (r == pid) break;
            if (r < 0) {
                status = 0; // reaped elsewhere (a host's SIGCHLD handler): no verdict
                break;
            }
            if (std::chrono::steady_clock::now() > end) {
                kill(pid, SIGKILL);
                waitpid(pid, &status, 0);
                throw Error(ENV_ERROR, what + ": reading it took over " +
                                           std::to_string(static_cast<int>(seconds)) +
                                           " s (a damaged file?)");
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        if (WIFSIGNALED(status))
            throw Error(ENV_ERROR, what + ": the NetCDF/HDF5 library crashed reading it (" +
                                       strsignal(WTERMSIG(status)) +
                                       "): the file is damaged; nothing was loaded");
        if (WIFEXITED(status) && WEXITSTATUS(status) != kRead && WEXITSTATUS(status) != kRefused)
            throw Error(ENV_ERROR, what + ": the NetCDF/HDF5 library failed reading it (exit " +
                                       std::to_string(WEXITSTATUS(status)) +
                                       "): the file is damaged; nothing was loaded");
    }
    // fork failed (no processes left): read it here, unprotected.
    attempt();
}

} // namespace undertow::waves
