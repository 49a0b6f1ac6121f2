// Data files must be regular files: a FIFO, a device or /dev/stdin would
// block a reader forever, and a folder is a mistake worth naming.
#pragma once

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "undertow/sdk/error.hpp"

namespace undertow::currents {

inline void require_regular_file(const std::string &path, const char *what) {
    struct stat st {};
    if (stat(path.c_str(), &st) != 0)
        throw Error(ENV_ERROR, std::string(what) + " '" + path + "': " + std::strerror(errno));
    if (!S_ISREG(st.st_mode))
        throw Error(ENV_ERROR, std::string(what) + " '" + path + "': not a regular file");
}

} // namespace undertow::currents
