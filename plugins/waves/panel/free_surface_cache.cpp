#include "panel/free_surface_cache.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

#include "undertow/waves/potential_flow_3d.hpp"

namespace undertow::waves {

namespace {

using cache_files::fnv1a;

// Bump the version whenever the solve's numbers could change.
constexpr char kMagic[16] = "undertow-fs2\n";
constexpr size_t kPerPanel = 45; // point, area normal, area moment, 18 complex of flux
constexpr size_t kPerNode = 74;  // added mass, damping, iterations, residual
constexpr size_t kMaxStoredPanels = 100000;
constexpr size_t kMaxNodes = 1000;

struct Header {
    char magic[16];
    uint64_t key, panels, nodes;
    uint64_t report_panels, report_wave_numbers, report_iterations, port_starboard;
    double report_residual, report_top_depth, report_seconds, top_depth, middle_depth;
    double fine_added_mass[36];
    uint64_t checksum; // cache_files::content_checksum
};

} // namespace

uint64_t free_surface_cache_key(const TriangleMesh &mesh, const std::vector<bool> &skip_face,
                                const Water &water, double submergence, size_t max_panels,
                                const PotentialFlow3d &infinite_fluid) {
    uint64_t h = fnv1a(cache_files::kFnvBasis, kMagic, sizeof kMagic);
    for (const auto &v : mesh.vertices) h = fnv1a(h, v.data(), 3 * sizeof(double));
    for (const auto &f : mesh.faces) h = fnv1a(h, f.data(), 3 * sizeof(int));
    for (bool b : skip_face) {
        const unsigned char c = b ? 1 : 0;
        h = fnv1a(h, &c, 1);
    }
    const double numbers[4] = {water.density, water.gravity, water.depth, submergence};
    h = fnv1a(h, numbers, sizeof numbers);
    const uint64_t panels = max_panels;
    h = fnv1a(h, &panels, sizeof panels);
    h = fnv1a(h, infinite_fluid.added_mass().data(), 36 * sizeof(double));
    const unsigned char symmetric = infinite_fluid.report().port_starboard ? 1 : 0;
    return fnv1a(h, &symmetric, 1);
}

std::string free_surface_cache_name(uint64_t key) {
    char name[48];
    std::snprintf(name, sizeof name, "flow-fs-%016llx.bin", static_cast<unsigned long long>(key));
    return name;
}

std::optional<FreeSurfaceState> read_free_surface_cache(int fd, uint64_t key, size_t nodes) {
    Header h{};
    const auto numbers = cache_files::read_solution_file(fd, h, [&]() -> std::optional<size_t> {
        if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0 || h.key != key || h.nodes != nodes ||
            nodes > kMaxNodes || h.panels > kMaxStoredPanels || h.panels != h.report_panels ||
            h.report_wave_numbers != nodes)
            return std::nullopt;
        return (kPerNode + kPerPanel * h.panels) * h.nodes;
    });
    if (!numbers) return std::nullopt;
    const std::vector<double> &data = *numbers;
    for (double v :
         {h.report_residual, h.report_top_depth, h.report_seconds, h.top_depth, h.middle_depth})
        if (!std::isfinite(v)) return std::nullopt;
    FreeSurfaceState s;
    for (int e = 0; e < 36; ++e) {
        if (!std::isfinite(h.fine_added_mass[e])) return std::nullopt;
        s.fine_added_mass.data()[e] = h.fine_added_mass[e];
    }
    s.report.panels = h.report_panels;
    s.report.wave_numbers = static_cast<int>(h.report_wave_numbers);
    s.report.iterations = static_cast<int>(std::min<uint64_t>(h.report_iterations, 1u << 30));
    s.report.residual = h.report_residual;
    s.report.top_depth = h.report_top_depth;
    s.report.seconds = h.report_seconds;
    s.port_starboard = h.port_starboard != 0;
    s.top_depth = h.top_depth;
    s.middle_depth = h.middle_depth;
    const double *d = data.data();
    s.nodes.resize(h.nodes);
    for (auto &node : s.nodes) {
        std::memcpy(node.added_mass.data(), d, 36 * sizeof(double));
        std::memcpy(node.damping.data(), d + 36, 36 * sizeof(double));
        node.iterations = static_cast<int>(std::clamp(d[72], 0.0, 1e9));
        node.residual = d[73];
        d += kPerNode;
        node.panels.resize(h.panels);
        for (auto &p : node.panels) {
            p.point = Eigen::Vector3d(d[0], d[1], d[2]);
            p.area_normal = Eigen::Vector3d(d[3], d[4], d[5]);
            p.area_moment = Eigen::Vector3d(d[6], d[7], d[8]);
            std::memcpy(static_cast<void *>(p.potential_flux.data()), d + 9, 36 * sizeof(double));
            d += kPerPanel;
        }
    }
    return s;
}

std::optional<FreeSurfaceState> read_free_surface_cache_file(const std::string &path, uint64_t key,
                                                             size_t nodes) {
    const int fd = cache_files::open_for_reading(path);
    return fd < 0 ? std::nullopt : read_free_surface_cache(fd, key, nodes);
}

std::string write_free_surface_cache(const cache_files::Folder &folder, uint64_t key,
                                     const FreeSurfaceState &s) {
    Header h{};
    std::memcpy(h.magic, kMagic, sizeof kMagic);
    h.key = key;
    h.nodes = s.nodes.size();
    h.panels = s.nodes.empty() ? 0 : s.nodes.front().panels.size();
    h.report_panels = s.report.panels;
    h.report_wave_numbers = static_cast<uint64_t>(s.report.wave_numbers);
    h.report_iterations = static_cast<uint64_t>(s.report.iterations);
    h.port_starboard = s.port_starboard ? 1 : 0;
    h.report_residual = s.report.residual;
    h.report_top_depth = s.report.top_depth;
    h.report_seconds = s.report.seconds;
    h.top_depth = s.top_depth;
    h.middle_depth = s.middle_depth;
    std::memcpy(h.fine_added_mass, s.fine_added_mass.data(), 36 * sizeof(double));
    std::vector<double> data;
    data.reserve((kPerNode + kPerPanel * h.panels) * h.nodes);
    for (const auto &node : s.nodes) {
        if (node.panels.size() != h.panels) return ""; // not a solution the file can hold
        data.insert(data.end(), node.added_mass.data(), node.added_mass.data() + 36);
        data.insert(data.end(), node.damping.data(), node.damping.data() + 36);
        data.push_back(node.iterations);
        data.push_back(node.residual);
        for (const auto &p : node.panels) {
            data.insert(data.end(), p.point.data(), p.point.data() + 3);
            data.insert(data.end(), p.area_normal.data(), p.area_normal.data() + 3);
            data.insert(data.end(), p.area_moment.data(), p.area_moment.data() + 3);
            const auto *flux = reinterpret_cast<const double *>(p.potential_flux.data());
            data.insert(data.end(), flux, flux + 36);
        }
    }
    h.checksum = cache_files::content_checksum(h, data);
    return folder.write(free_surface_cache_name(key), &h, sizeof h, data);
}

} // namespace undertow::waves
