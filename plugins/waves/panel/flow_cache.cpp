#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <mutex>
#include <string>
#include <unistd.h>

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
constexpr char kMagic[16] = "undertow-flow3\n";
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
    double residual, asymmetry, added_mass[36];
};

std::string cache_path(uint64_t key) {
    const char *dir = std::getenv("UNDERTOW_FLOW_CACHE");
    if (!dir || !*dir) return "";
    char name[40];
    std::snprintf(name, sizeof name, "/flow-%016llx.bin", static_cast<unsigned long long>(key));
    return std::string(dir) + name;
}

std::shared_ptr<const PotentialFlow3d> read_cached(const std::string &path, const Key &k,
                                                   uint64_t key) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return nullptr;
    Header h{};
    if (!in.read(reinterpret_cast<char *>(&h), sizeof h)) return nullptr;
    if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0 || h.key != key ||
        h.vertices != k.vertices.size() || h.faces != k.faces.size() ||
        h.panels > kMaxStoredPanels || h.panels != h.report_panels)
        return nullptr;
    std::vector<double> data(kPerPanel * h.panels);
    if (!in.read(reinterpret_cast<char *>(data.data()),
                 static_cast<std::streamsize>(data.size() * sizeof(double))))
        return nullptr;
    if (in.peek() != std::char_traits<char>::eof()) return nullptr;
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
    Matrix6d a;
    for (int e = 0; e < 36; ++e) {
        if (!std::isfinite(h.added_mass[e])) return nullptr;
        a.data()[e] = h.added_mass[e];
    }
    FlowSolveReport r;
    r.faces = h.report_faces;
    r.faces_inside = h.report_faces_inside;
    r.panels = h.report_panels;
    r.iterations = static_cast<int>(h.report_iterations);
    r.residual = h.residual;
    r.asymmetry = h.asymmetry;
    r.port_starboard = h.symmetric != 0;
    return std::make_shared<const PotentialFlow3d>(std::move(panels), a, r);
}

// Written whole under a temporary name and renamed, so that a reader never
// sees half a file; a failure leaves no file and costs only the next solve.
void write_cached(const std::string &path, const Key &k, uint64_t key,
                  const PotentialFlow3d &flow) {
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
    h.residual = r.residual;
    h.asymmetry = r.asymmetry;
    for (int e = 0; e < 36; ++e) h.added_mass[e] = flow.added_mass().data()[e];
    std::vector<double> data;
    data.reserve(kPerPanel * flow.panels().size());
    for (const FlowPanel &p : flow.panels()) {
        data.insert(data.end(), p.point.data(), p.point.data() + 3);
        data.insert(data.end(), p.area_normal.data(), p.area_normal.data() + 3);
        data.insert(data.end(), p.area_moment.data(), p.area_moment.data() + 3);
        data.insert(data.end(), p.potential_flux.data(), p.potential_flux.data() + 18);
    }
    const std::string temp = path + ".tmp" + std::to_string(getpid());
    {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char *>(&h), sizeof h);
        out.write(reinterpret_cast<const char *>(data.data()),
                  static_cast<std::streamsize>(data.size() * sizeof(double)));
        out.close();
        if (!out) {
            std::remove(temp.c_str());
            return;
        }
    }
    if (std::rename(temp.c_str(), path.c_str()) != 0) std::remove(temp.c_str());
}

} // namespace

std::shared_ptr<const PotentialFlow3d> shared_potential_flow(const TriangleMesh &mesh,
                                                             const std::vector<bool> &skip_face,
                                                             double density, size_t max_panels) {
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
    const std::string path = cache_path(hash);
    std::shared_ptr<const PotentialFlow3d> flow;
    if (!path.empty()) flow = read_cached(path, key, hash);
    if (!flow) {
        flow = std::make_shared<const PotentialFlow3d>(mesh, skip_face, density, max_panels);
        if (!path.empty()) write_cached(path, key, hash, *flow);
    }
    std::lock_guard lock(mutex);
    kept.emplace_front(std::move(key), flow);
    if (kept.size() > kKept) kept.pop_back();
    return flow;
}

} // namespace undertow::waves
