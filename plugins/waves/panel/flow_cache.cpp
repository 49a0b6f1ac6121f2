#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <mutex>
#include <string>

#include "undertow/waves/potential_flow_3d.hpp"

namespace undertow::waves {

namespace {

struct Key {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<int, 3>> faces;
    std::vector<bool> skip;
    double density = 0;
    size_t max_panels = 0;
    bool operator==(const Key &o) const {
        return density == o.density && max_panels == o.max_panels && faces == o.faces &&
               skip == o.skip && vertices == o.vertices;
    }
};

constexpr size_t kKept = 8;

// The disk cache's file: a fixed header, then every number as it is in
// memory. Bump the version whenever the solve's numbers could change.
constexpr char kMagic[16] = "undertow-flow8\n";
constexpr size_t kPerPanel = 27; // point, area normal, area moment, 18 of potential flux
constexpr size_t kMaxStoredPanels = 100000;

uint64_t fnv1a(uint64_t h, const void *data, size_t n) {
    const auto *p = static_cast<const unsigned char *>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
    return h;
}

uint64_t key_hash(const Key &k) {
    uint64_t h = 14695981039346656037ull;
    h = fnv1a(h, kMagic, sizeof kMagic);
    for (const auto &v : k.vertices) h = fnv1a(h, v.data(), 3 * sizeof(double));
    for (const auto &f : k.faces) h = fnv1a(h, f.data(), 3 * sizeof(int));
    for (bool b : k.skip) {
        const unsigned char c = b ? 1 : 0;
        h = fnv1a(h, &c, 1);
    }
    h = fnv1a(h, &k.density, sizeof k.density);
    const uint64_t panels = k.max_panels;
    return fnv1a(h, &panels, sizeof panels);
}

struct Header {
    char magic[16];
    uint64_t key, vertices, faces, panels;
    uint64_t report_faces, report_faces_inside, report_panels, report_iterations, symmetric;
    uint64_t report_faces_solved, report_levels, report_coarse_panels;
    double residual, asymmetry, length, added_mass[36], coarse_added_mass[36];
    // FNV-1a of the header (with this field zero) and every number after it:
    // a file with the right header and wrong numbers is not a solution.
    uint64_t checksum;
};

uint64_t content_checksum(Header h, const std::vector<double> &data) {
    h.checksum = 0;
    return fnv1a(fnv1a(14695981039346656037ull, &h, sizeof h), data.data(),
                 data.size() * sizeof(double));
}

std::string cache_name(uint64_t key) {
    char name[40];
    std::snprintf(name, sizeof name, "flow-%016llx.bin", static_cast<unsigned long long>(key));
    return name;
}

// A problem with the cache costs only the next solve; it is said once per
// process, in the first model's messages that meets it.
std::string said_once(const std::string &what) {
    static std::atomic<bool> said{false};
    return said.exchange(true) ? "" : "3-D flow cache: " + what + " (later solves are not kept)";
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

// The checks on an open file: only a regular file of this user's, of exactly
// the size its header says, whose checksum holds, for these inputs.
std::shared_ptr<const PotentialFlow3d> read_cached(int fd, const Key &k, uint64_t key) {
    struct Closer {
        int fd;
        ~Closer() { close(fd); }
    } closer{fd};
    struct stat st {};
    if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode) || st.st_uid != geteuid()) return nullptr;
    Header h{};
    if (!read_all(fd, &h, sizeof h)) return nullptr;
    if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0 || h.key != key ||
        h.vertices != k.vertices.size() || h.faces != k.faces.size() ||
        h.panels > kMaxStoredPanels || h.panels != h.report_panels)
        return nullptr;
    std::vector<double> data(kPerPanel * h.panels);
    if (static_cast<uintmax_t>(st.st_size) != sizeof h + data.size() * sizeof(double) ||
        !read_all(fd, data.data(), data.size() * sizeof(double)))
        return nullptr;
    if (content_checksum(h, data) != h.checksum) return nullptr;
    for (double v : data)
        if (!std::isfinite(v)) return nullptr;
    std::vector<FlowPanel> panels(h.panels);
    for (size_t i = 0; i < h.panels; ++i) {
        const double *d = data.data() + kPerPanel * i;
        panels[i].point = Eigen::Vector3d(d[0], d[1], d[2]);
        panels[i].area_normal = Eigen::Vector3d(d[3], d[4], d[5]);
        panels[i].area_moment = Eigen::Vector3d(d[6], d[7], d[8]);
        for (int e = 0; e < 18; ++e) panels[i].potential_flux.data()[e] = d[9 + e];
    }
    Matrix6d a, coarse;
    for (int e = 0; e < 36; ++e) {
        if (!std::isfinite(h.added_mass[e]) || !std::isfinite(h.coarse_added_mass[e]))
            return nullptr;
        a.data()[e] = h.added_mass[e];
        coarse.data()[e] = h.coarse_added_mass[e];
    }
    if (h.report_levels > 6 || h.report_coarse_panels > h.report_panels || !std::isfinite(h.length))
        return nullptr;
    FlowSolveReport r;
    r.faces = h.report_faces;
    r.faces_inside = h.report_faces_inside;
    r.panels = h.report_panels;
    r.iterations = static_cast<int>(h.report_iterations);
    r.residual = h.residual;
    r.asymmetry = h.asymmetry;
    r.port_starboard = h.symmetric != 0;
    r.faces_solved = h.report_faces_solved;
    r.refinement_levels = static_cast<int>(h.report_levels);
    r.coarse_panels = h.report_coarse_panels;
    r.length = h.length;
    r.coarse_added_mass = coarse;
    return std::make_shared<const PotentialFlow3d>(std::move(panels), a, r);
}

// Written whole under a temporary name made exclusively (mkstemp: O_EXCL,
// 0600) and renamed, so that a reader never sees half a file; a failure
// leaves no file, costs only the next solve, and is said once.
std::string write_cached(int folder, const std::string &dir, const std::string &name, const Key &k,
                         uint64_t key, const PotentialFlow3d &flow) {
    Header h{};
    std::memcpy(h.magic, kMagic, sizeof kMagic);
    h.key = key;
    h.vertices = k.vertices.size();
    h.faces = k.faces.size();
    h.panels = flow.panels().size();
    const FlowSolveReport &r = flow.report();
    h.report_faces = r.faces;
    h.report_faces_inside = r.faces_inside;
    h.report_panels = r.panels;
    h.report_iterations = static_cast<uint64_t>(r.iterations);
    h.symmetric = r.port_starboard ? 1 : 0;
    h.report_faces_solved = r.faces_solved;
    h.report_levels = static_cast<uint64_t>(r.refinement_levels);
    h.report_coarse_panels = r.coarse_panels;
    h.residual = r.residual;
    h.asymmetry = r.asymmetry;
    h.length = r.length;
    for (int e = 0; e < 36; ++e) {
        h.added_mass[e] = flow.added_mass().data()[e];
        h.coarse_added_mass[e] = r.coarse_added_mass.data()[e];
    }
    std::vector<double> data;
    data.reserve(kPerPanel * flow.panels().size());
    for (const FlowPanel &p : flow.panels()) {
        data.insert(data.end(), p.point.data(), p.point.data() + 3);
        data.insert(data.end(), p.area_normal.data(), p.area_normal.data() + 3);
        data.insert(data.end(), p.area_moment.data(), p.area_moment.data() + 3);
        data.insert(data.end(), p.potential_flux.data(), p.potential_flux.data() + 18);
    }
    h.checksum = content_checksum(h, data);
    std::string temp = dir + "/" + name + ".tmp" + std::to_string(getpid()) + ".XXXXXX";
    const int fd = mkostemp(temp.data(), O_CLOEXEC);
    if (fd < 0) return said_once("cannot create a file in " + dir + ": " + std::strerror(errno));
    const std::string temp_name = temp.substr(dir.size() + 1);
    const bool written =
        write_all(fd, &h, sizeof h) && write_all(fd, data.data(), data.size() * sizeof(double));
    const int write_errno = errno;
    if (close(fd) != 0 || !written) {
        unlinkat(folder, temp_name.c_str(), 0);
        return said_once("cannot write " + temp + ": " +
                         std::strerror(written ? errno : write_errno));
    }
    if (renameat(folder, temp_name.c_str(), folder, name.c_str()) != 0) {
        const int e = errno;
        unlinkat(folder, temp_name.c_str(), 0);
        return said_once("cannot rename " + temp + " into place: " + std::strerror(e));
    }
    return "";
}

} // namespace

std::shared_ptr<const PotentialFlow3d> read_flow_cache_file(const std::string &path,
                                                            const TriangleMesh &mesh,
                                                            const std::vector<bool> &skip_face,
                                                            double density, size_t max_panels) {
    const Key key{mesh.vertices, mesh.faces, skip_face, density, max_panels};
    const int fd = open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
    return fd < 0 ? nullptr : read_cached(fd, key, key_hash(key));
}

std::string flow_cache_file_name(const TriangleMesh &mesh, const std::vector<bool> &skip_face,
                                 double density, size_t max_panels) {
    return cache_name(key_hash(Key{mesh.vertices, mesh.faces, skip_face, density, max_panels}));
}

std::shared_ptr<const PotentialFlow3d> shared_potential_flow(const TriangleMesh &mesh,
                                                             const std::vector<bool> &skip_face,
                                                             double density, size_t max_panels,
                                                             std::string *note) {
    static std::mutex mutex;
    static std::deque<std::pair<Key, std::shared_ptr<const PotentialFlow3d>>> kept;
    Key key{mesh.vertices, mesh.faces, skip_face, density, max_panels};
    {
        std::lock_guard lock(mutex);
        for (auto it = kept.begin(); it != kept.end(); ++it)
            if (it->first == key) {
                auto hit = *it;
                kept.erase(it);
                kept.push_front(hit);
                return hit.second;
            }
    }
    // Solved outside the lock: two threads asking for one new mesh both
    // solve it, and get the same bits.
    const uint64_t hash = key_hash(key);
    const std::string name = cache_name(hash);
    std::string problem;
    const std::string dir = cache_folder();
    const int folder = dir.empty() ? -1 : open_cache_folder(dir.c_str(), problem);
    if (folder >= 0) remove_abandoned_temporaries(folder);
    std::shared_ptr<const PotentialFlow3d> flow;
    // Not blocking on a FIFO planted at the name, not following a link.
    if (folder >= 0)
        if (const int fd =
                openat(folder, name.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
            fd >= 0)
            flow = read_cached(fd, key, hash);
    if (!flow) {
        flow = std::make_shared<const PotentialFlow3d>(mesh, skip_face, density, max_panels);
        if (folder >= 0) problem = write_cached(folder, dir, name, key, hash, *flow);
        if (folder >= 0 && problem.empty()) prune(folder);
    }
    if (folder >= 0) close(folder);
    if (note) *note = problem;
    std::lock_guard lock(mutex);
    kept.emplace_front(std::move(key), flow);
    if (kept.size() > kKept) kept.pop_back();
    return flow;
}

} // namespace undertow::waves
