#include "output/output_files.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "undertow/sdk/error.hpp"

namespace undertow::output {

namespace {

std::string temporary(const std::string &folder, const std::string &name) {
    return folder + "/." + name + ".tmp-" + std::to_string(getpid());
}

// The process id a temporary of ours carries (".NAME.tmp-PID",
// ".staging-PID"), or 0 for any other name.
long owner_pid(const std::string &name) {
    if (name.empty() || name[0] != '.') return 0;
    size_t at = name.rfind(".tmp-");
    size_t skip = 5;
    if (name.rfind(".staging-", 0) == 0) at = 0, skip = 9;
    if (at == std::string::npos) return 0;
    const std::string digits = name.substr(at + skip);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return 0;
    return std::strtol(digits.c_str(), nullptr, 10);
}

// What a killed run left behind: temporaries whose process is gone.
void remove_abandoned(const std::string &folder) {
    std::error_code ec;
    for (const auto &entry : std::filesystem::directory_iterator(folder, ec)) {
        const std::string name = entry.path().filename().string();
        const long pid = owner_pid(name);
        if (pid <= 0 || pid == getpid() || kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH)
            continue;
        std::error_code rm;
        std::filesystem::remove_all(entry.path(), rm);
        if (!rm)
            std::fprintf(stderr, "undertow: removed %s, left by a run that ended (process %ld)\n",
                         entry.path().c_str(), pid);
    }
}

} // namespace

OutputFiles::OutputFiles(std::string folder, bool overwrite)
    : folder_(std::move(folder)), overwrite_(overwrite) {
    std::error_code ec;
    std::filesystem::create_directories(folder_, ec);
    if (ec || !std::filesystem::is_directory(folder_))
        throw Error(ENV_ERROR, folder_ + ": cannot make the output folder" +
                                   (ec ? " (" + ec.message() + ")" : ""));
    remove_abandoned(folder_);
}

OutputFiles::~OutputFiles() {
    std::error_code ec;
    if (!staging_.empty()) std::filesystem::remove_all(staging_, ec);
    if (committed_) return;
    for (const auto &name : names_) std::remove(temporary(folder_, name).c_str());
}

std::string OutputFiles::staging() {
    if (staging_.empty()) {
        staging_ = folder_ + "/.staging-" + std::to_string(getpid());
        std::error_code ec;
        std::filesystem::create_directories(staging_, ec);
        if (ec) throw Error(ENV_ERROR, staging_ + ": cannot make it (" + ec.message() + ")");
    }
    return staging_;
}

std::string OutputFiles::path_for(const std::string &name) {
    const std::string final = final_path(name);
    if (!overwrite_ && std::filesystem::exists(std::filesystem::symlink_status(final)))
        throw Error(ENV_ERROR, final + " exists; give --force to replace it (nothing was written)");
    names_.push_back(name);
    return temporary(folder_, name);
}

std::string OutputFiles::final_path(const std::string &name) const { return folder_ + "/" + name; }

void OutputFiles::commit() {
    std::vector<std::string> staged;
    if (!staging_.empty())
        for (const auto &entry : std::filesystem::directory_iterator(staging_))
            if (entry.is_regular_file()) staged.push_back(entry.path().filename().string());
    for (const auto &name : staged)
        if (!overwrite_ &&
            std::filesystem::exists(std::filesystem::symlink_status(final_path(name))))
            throw Error(ENV_ERROR, final_path(name) +
                                       " exists; give --force to replace it (nothing was written)");
    for (const auto &name : staged)
        if (std::rename((staging_ + "/" + name).c_str(), final_path(name).c_str()) != 0)
            throw Error(ENV_ERROR,
                        final_path(name) + ": cannot move into place: " + std::strerror(errno));
    for (const auto &name : names_)
        if (std::rename(temporary(folder_, name).c_str(), final_path(name).c_str()) != 0)
            throw Error(ENV_ERROR,
                        final_path(name) + ": cannot move into place: " + std::strerror(errno));
    committed_ = true;
}

void close_checked(std::ofstream &out, const std::string &path) {
    errno = 0;
    out.close();
    if (!out)
        throw Error(ENV_ERROR, path + ": write failed" +
                                   (errno ? std::string(" (") + std::strerror(errno) + ")" : ""));
}

} // namespace undertow::output
