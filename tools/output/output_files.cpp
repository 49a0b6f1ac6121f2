#include "output/output_files.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "undertow/sdk/error.hpp"

namespace undertow::output {

namespace {

std::string temporary(const std::string &folder, const std::string &name) {
    return folder + "/." + name + ".tmp-" + std::to_string(getpid());
}

} // namespace

OutputFiles::OutputFiles(std::string folder, bool overwrite)
    : folder_(std::move(folder)), overwrite_(overwrite) {
    std::error_code ec;
    std::filesystem::create_directories(folder_, ec);
    if (ec || !std::filesystem::is_directory(folder_))
        throw Error(ENV_ERROR, folder_ + ": cannot make the output folder" +
                                   (ec ? " (" + ec.message() + ")" : ""));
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
