#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>
#include <string>

#include "panel/cache_files.hpp"
#include "undertow/waves/potential_flow_3d.hpp"

namespace undertow::waves {

using cache_files::fnv1a;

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

uint64_t key_hash(const Key &k) {
    uint64_t h = cache_files::kFnvBasis;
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
    uint64_t checksum; // cache_files::content_checksum
};

std::string cache_name(uint64_t key) {
    char name[40];
    std::snprintf(name, sizeof name, "flow-%016llx.bin", static_cast<unsigned long long>(key));
    return name;
}

// The file's own checks, for these inputs (cache_files.hpp the rest).
std::shared_ptr<const PotentialFlow3d> read_cached(int fd, const Key &k, uint64_t key) {
    Header h{};
    const auto numbers = cache_files::read_solution_file(fd, h, [&]() -> std::optional<size_t> {
        if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0 || h.key != key ||
            h.vertices != k.vertices.size() || h.faces != k.faces.size() ||
            h.panels > kMaxStoredPanels || h.panels != h.report_panels)
            return std::nullopt;
        return kPerPanel * h.panels;
    });
    if (!numbers) return nullptr;
    const std::vector<double> &data = *numbers;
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

// The solution's file, written through the folder (cache_files.hpp).
std::string write_cached(const cache_files::Folder &folder, const std::string &name, const Key &k,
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
    h.checksum = cache_files::content_checksum(h, data);
    return folder.write(name, &h, sizeof h, data);
}

} // namespace

std::shared_ptr<const PotentialFlow3d> read_flow_cache_file(const std::string &path,
                                                            const TriangleMesh &mesh,
                                                            const std::vector<bool> &skip_face,
                                                            double density, size_t max_panels) {
    const Key key{mesh.vertices, mesh.faces, skip_face, density, max_panels};
    const int fd = cache_files::open_for_reading(path);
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
    const cache_files::Folder folder;
    std::string problem = folder.note();
    std::shared_ptr<const PotentialFlow3d> flow;
    if (const int fd = folder.open_for_reading(name); fd >= 0) flow = read_cached(fd, key, hash);
    if (!flow) {
        flow = std::make_shared<const PotentialFlow3d>(mesh, skip_face, density, max_panels);
        if (folder.usable()) problem = write_cached(folder, name, key, hash, *flow);
    }
    if (note) *note = problem;
    std::lock_guard lock(mutex);
    kept.emplace_front(std::move(key), flow);
    if (kept.size() > kKept) kept.pop_back();
    return flow;
}

} // namespace undertow::waves
