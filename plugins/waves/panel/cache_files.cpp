#include "panel/cache_files.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

namespace undertow::waves::cache_files {

uint64_t fnv1a(uint64_t h, const void *data, size_t n) {
    const auto *p = static_cast<const unsigned char *>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

std::string said_once(const std::string &what) {
    static std::atomic<bool> said{false};
    return said.exchange(true) ? "" : "3-D flow cache: " + what + " (later solves are not kept)";
}

bool read_all(int fd, void *buffer, size_t bytes) {
    auto *p = static_cast<char *>(buffer);
    while (bytes > 0) {
        const ssize_t n = read(fd, p, bytes);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n, bytes -= static_cast<size_t>(n);
    }
    return true;
}

int open_for_reading(const std::string &path) {
    return open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
}

std::optional<std::vector<double>>
read_numbers(int fd, void *header, size_t header_bytes,
             const std::function<std::optional<size_t>()> &count,
             const std::function<bool(const std::vector<double> &)> &checked) {
    struct Closer {
        int fd;
        ~Closer() { close(fd); }
    } closer{fd};
    struct stat st {};
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_uid != geteuid()) return std::nullopt;
    if (!read_all(fd, header, header_bytes)) return std::nullopt;
    const std::optional<size_t> n = count();
    if (!n || static_cast<uintmax_t>(st.st_size) != header_bytes + *n * sizeof(double))
        return std::nullopt;
    std::vector<double> data(*n);
    if (!read_all(fd, data.data(), data.size() * sizeof(double)) || !checked(data))
        return std::nullopt;
    for (double v : data)
        if (!std::isfinite(v)) return std::nullopt;
    return data;
}

namespace {

bool write_all(int fd, const void *buffer, size_t bytes) {
    const auto *p = static_cast<const char *>(buffer);
    while (bytes > 0) {
        const ssize_t n = write(fd, p, bytes);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        p += n, bytes -= static_cast<size_t>(n);
    }
    return true;
}

// The folder, opened and checked: a directory of this user's, private (0700),
// made so when it is not. Another user's folder, or one another user could
// write to, would let them plant a file or a link at a name this process
// then reads or writes. Returns -1 (and sets note) when it cannot be used.
int open_cache_folder(const char *dir, std::string &note) {
    // The folders that are missing on the way, each made private.
    const std::string path = dir;
    for (size_t slash = path.find('/', 1); slash != std::string::npos;
         slash = path.find('/', slash + 1))
        mkdir(path.substr(0, slash).c_str(), 0700);
    if (mkdir(dir, 0700) != 0 && errno != EEXIST) {
        note =
            said_once(std::string("cannot make the folder ") + dir + ": " + std::strerror(errno));
        return -1;
    }
    const int fd = open(dir, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) {
        note =
            said_once(std::string("cannot open the folder ") + dir + ": " + std::strerror(errno));
        return -1;
    }
    struct stat st {};
    if (fstat(fd, &st) != 0 || st.st_uid != geteuid()) {
        note = said_once(std::string("the folder ") + dir + " is not this user's: not used");
        close(fd);
        return -1;
    }
    if ((st.st_mode & 077) != 0 && fchmod(fd, 0700) != 0) {
        note = said_once(std::string("the folder ") + dir + " is open to other users and cannot " +
                         "be made private: " + std::strerror(errno));
        close(fd);
        return -1;
    }
    return fd;
}

// The folder: UNDERTOW_FLOW_CACHE names it ("off": no disk cache), else the
// user's cache folder, $XDG_CACHE_HOME/undertow or ~/.cache/undertow.
std::string cache_folder() {
    if (const char *dir = std::getenv("UNDERTOW_FLOW_CACHE"); dir && *dir)
        return std::strcmp(dir, "off") == 0 ? "" : dir;
    if (const char *xdg = std::getenv("XDG_CACHE_HOME"); xdg && xdg[0] == '/')
        return std::string(xdg) + "/undertow";
    if (const char *home = std::getenv("HOME"); home && home[0] == '/') {
        return std::string(home) + "/.cache/undertow";
    }
    return "";
}

// The cache's size bound, bytes: UNDERTOW_FLOW_CACHE_MAX_MB (default 2048).
uintmax_t cache_bytes_max() {
    const char *mb = std::getenv("UNDERTOW_FLOW_CACHE_MAX_MB");
    char *end = nullptr;
    const double v = mb && *mb ? std::strtod(mb, &end) : 2048.0;
    return v > 0 && std::isfinite(v) && (!mb || !*mb || !*end)
               ? static_cast<uintmax_t>(v * 1024 * 1024)
               : uintmax_t{2048} << 20;
}

// Over the bound, the least recently written solutions go first.
void prune(int folder) {
    const int fd = dup(folder);
    DIR *d = fd >= 0 ? fdopendir(fd) : nullptr;
    if (!d) {
        if (fd >= 0) close(fd);
        return;
    }
    rewinddir(d); // a dup shares its offset with every other reader of the folder
    struct Entry {
        std::string name;
        timespec written;
        uintmax_t bytes;
    };
    std::vector<Entry> entries;
    uintmax_t total = 0;
    while (const dirent *e = readdir(d)) {
        const std::string name = e->d_name;
        if (name.rfind("flow-", 0) != 0 || name.size() < 9 ||
            name.compare(name.size() - 4, 4, ".bin") != 0)
            continue;
        struct stat st {};
        if (fstatat(dirfd(d), name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0 || !S_ISREG(st.st_mode))
            continue;
        entries.push_back({name, st.st_mtim, static_cast<uintmax_t>(st.st_size)});
        total += static_cast<uintmax_t>(st.st_size);
    }
    std::sort(entries.begin(), entries.end(), [](const Entry &a, const Entry &b) {
        return a.written.tv_sec != b.written.tv_sec ? a.written.tv_sec < b.written.tv_sec
                                                    : a.written.tv_nsec < b.written.tv_nsec;
    });
    const uintmax_t most = cache_bytes_max();
    for (size_t i = 0; total > most && i + 1 < entries.size(); ++i)
        if (unlinkat(dirfd(d), entries[i].name.c_str(), 0) == 0) total -= entries[i].bytes;
    closedir(d);
}

// Temporary files are "<name>.tmp<pid>.XXXXXX"; one whose process is gone
// was left by a killed run.
void remove_abandoned_temporaries(int folder) {
    static std::once_flag once;
    std::call_once(once, [&] {
        const int fd = dup(folder);
        DIR *d = fd >= 0 ? fdopendir(fd) : nullptr;
        if (!d) {
            if (fd >= 0) close(fd);
            return;
        }
        rewinddir(d);
        while (const dirent *e = readdir(d)) {
            const std::string name = e->d_name;
            const size_t tmp = name.find(".bin.tmp");
            if (name.rfind("flow-", 0) != 0 || tmp == std::string::npos) continue;
            const long pid = std::strtol(name.c_str() + tmp + 8, nullptr, 10);
            if (pid > 0 && kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
                unlinkat(dirfd(d), name.c_str(), 0);
        }
        closedir(d);
    });
}

} // namespace

Folder::Folder() {
    dir_ = cache_folder();
    fd_ = dir_.empty() ? -1 : open_cache_folder(dir_.c_str(), note_);
    if (fd_ >= 0) remove_abandoned_temporaries(fd_);
}

Folder::~Folder() {
    if (fd_ >= 0) close(fd_);
}

int Folder::open_for_reading(const std::string &name) const {
    return fd_ < 0 ? -1 : openat(fd_, name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
}

std::string Folder::write(const std::string &name, const void *header, size_t header_bytes,
                          const std::vector<double> &data) const {
    if (fd_ < 0) return note_;
    std::string temp = dir_ + "/" + name + ".tmp" + std::to_string(getpid()) + ".XXXXXX";
    const int fd = mkostemp(temp.data(), O_CLOEXEC);
    if (fd < 0) return said_once("cannot create a file in " + dir_ + ": " + std::strerror(errno));
    const std::string temp_name = temp.substr(dir_.size() + 1);
    const bool written = write_all(fd, header, header_bytes) &&
                         write_all(fd, data.data(), data.size() * sizeof(double));
    const int write_errno = errno;
    if (close(fd) != 0 || !written) {
        unlinkat(fd_, temp_name.c_str(), 0);
        return said_once("cannot write " + temp + ": " +
                         std::strerror(written ? errno : write_errno));
    }
    if (renameat(fd_, temp_name.c_str(), fd_, name.c_str()) != 0) {
        const int e = errno;
        unlinkat(fd_, temp_name.c_str(), 0);
        return said_once("cannot rename " + temp + " into place: " + std::strerror(e));
    }
    prune(fd_);
    return "";
}

} // namespace undertow::waves::cache_files
