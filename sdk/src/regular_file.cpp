#include "undertow/sdk/regular_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "undertow/sdk/error.hpp"

namespace undertow {

namespace {

Error file_error(const std::string &path, const char *what, const std::string &why) {
    return Error(ENV_ERROR, std::string(what) + " '" + path + "': " + why);
}

std::string kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "a folder, not a file";
    if (S_ISFIFO(mode)) return "a pipe (FIFO), not a regular file: reading it could block for ever";
    if (S_ISCHR(mode) || S_ISBLK(mode))
        return "a device, not a regular file: reading it could block or never end";
    if (S_ISSOCK(mode)) return "a socket, not a regular file";
    return "not a regular file";
}

// Opened without blocking (a FIFO with no writer would block open itself),
// checked on the descriptor; the caller closes it.
int open_checked(const std::string &path, const char *what, std::uintmax_t max_bytes) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) throw file_error(path, what, std::strerror(errno));
    struct stat st {};
    std::string why;
    if (fstat(fd, &st) != 0)
        why = std::strerror(errno);
    else if (!S_ISREG(st.st_mode))
        why = kind_of(st.st_mode);
    else if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
        why = std::to_string(st.st_size) + " bytes, more than the limit of " +
              std::to_string(max_bytes);
    if (!why.empty()) {
        ::close(fd);
        throw file_error(path, what, why);
    }
    return fd;
}

} // namespace

void require_regular_file(const std::string &path, const char *what, std::uintmax_t max_bytes) {
    ::close(open_checked(path, what, max_bytes));
}

std::string read_regular_file(const std::string &path, const char *what, std::uintmax_t max_bytes) {
    const int fd = open_checked(path, what, max_bytes);
    std::string out;
    char buf[1 << 16];
    for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            const int e = errno;
            ::close(fd);
            throw file_error(path, what, std::strerror(e));
        }
        if (n == 0) break;
        out.append(buf, static_cast<size_t>(n));
        // The file may grow after the check.
        if (out.size() > max_bytes) {
            ::close(fd);
            throw file_error(path, what,
                             "more than the limit of " + std::to_string(max_bytes) + " bytes");
        }
    }
    ::close(fd);
    return out;
}

} // namespace undertow
