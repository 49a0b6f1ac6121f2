#include "undertow/waves/embree_solid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include "undertow/sdk/error.hpp"

namespace undertow::waves {

struct EmbreeSolid::Impl {
    RTCDevice device = nullptr;
    // One scene per parity group: a fin's face that coincides with the
    // hull's would hide one of the two crossings in a shared scene.
    std::vector<RTCScene> scenes;
    double scale = 1; // mesh size, to step past a hit
};

namespace {

// Closed parts get groups 0..62 in the order they are found;
// the open parts, and closed parts past 62, share group 63.
constexpr int kSharedGroup = 63;

std::vector<uint8_t> parity_groups(const TriangleMesh &mesh) {
    const std::vector<int> part = face_parts(mesh);
    const int parts = part.empty() ? 0 : *std::max_element(part.begin(), part.end()) + 1;
    // A part is closed when each of its edges is used an even number of
    // times (twice on a manifold; four times where two tubes touch).
    std::vector<std::map<std::pair<int, int>, int>> edges(static_cast<size_t>(parts));
    for (size_t f = 0; f < mesh.faces.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            int a = mesh.faces[f][k], b = mesh.faces[f][(k + 1) % 3];
            if (a > b) std::swap(a, b);
            ++edges[static_cast<size_t>(part[f])][{a, b}];
        }
    std::vector<int> group_of(static_cast<size_t>(parts), kSharedGroup);
    int next = 0;
    for (int p = 0; p < parts && next < kSharedGroup; ++p) {
        bool closed = true;
        for (const auto &e : edges[static_cast<size_t>(p)]) closed = closed && e.second % 2 == 0;
        if (closed) group_of[static_cast<size_t>(p)] = next++;
    }
    std::vector<uint8_t> g(mesh.faces.size());
    for (size_t f = 0; f < mesh.faces.size(); ++f)
        g[f] = static_cast<uint8_t>(group_of[static_cast<size_t>(part[f])]);
    return g;
}

} // namespace

namespace {

// Devices and scenes are made and released one at a time in the process:
// Embree's device set-up shares state between devices (ThreadSanitizer saw
// two threads' rtcNewDevice race inside libembree3 in the threaded host
// test). A vehicle's BVH builds in milliseconds; queries stay concurrent.
std::mutex &embree_setup_mutex() {
    static std::mutex m;
    return m;
}

void embree_error(void *user, RTCError, const char *message) {
    auto *text = static_cast<std::string *>(user);
    if (text->empty()) *text = message ? message : "unknown Embree error";
}
} // namespace

EmbreeSolid::EmbreeSolid(const TriangleMesh &mesh) : impl_(std::make_unique<Impl>()) {
    const std::lock_guard lock(embree_setup_mutex());
    // One worker thread: the BVH of a vehicle mesh builds in milliseconds, and
    // a plugin must not start a thread pool inside its host.
    impl_->device = rtcNewDevice("threads=1");
    if (!impl_->device) throw Error(ENV_ERROR, "Embree: cannot create a device");
    static thread_local std::string error;
    error.clear();
    rtcSetDeviceErrorFunction(impl_->device, embree_error, &error);
    const std::vector<uint8_t> group = parity_groups(mesh);
    std::map<int, std::vector<size_t>> faces_of;
    for (size_t i = 0; i < mesh.faces.size(); ++i) faces_of[group[i]].push_back(i);
    for (const auto &[g, faces] : faces_of) {
        RTCScene scene = rtcNewScene(impl_->device);
        impl_->scenes.push_back(scene);
        // Low quality: a section needs a few rays per contour, so build time
        // counts more than query speed (measured on 1e5 triangles, one
        // thread: low 25 ms, high 114 ms, and slicing no slower).
        rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_LOW);
        RTCGeometry geom = rtcNewGeometry(impl_->device, RTC_GEOMETRY_TYPE_TRIANGLE);
        auto *v = static_cast<float *>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                               RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                               mesh.vertices.size()));
        auto *f = static_cast<unsigned *>(rtcSetNewGeometryBuffer(
            geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), faces.size()));
        if (!v || !f) {
            rtcReleaseGeometry(geom);
            throw Error(ENV_ERROR, "Embree: cannot allocate the mesh buffers: " + error);
        }
        for (size_t i = 0; i < mesh.vertices.size(); ++i)
            for (int k = 0; k < 3; ++k) v[3 * i + k] = static_cast<float>(mesh.vertices[i][k]);
        for (size_t i = 0; i < faces.size(); ++i)
            for (int k = 0; k < 3; ++k)
                f[3 * i + k] = static_cast<unsigned>(mesh.faces[faces[i]][k]);
        rtcCommitGeometry(geom);
        rtcAttachGeometry(scene, geom);
        rtcReleaseGeometry(geom);
        rtcCommitScene(scene);
    }
    if (!error.empty()) throw Error(ENV_ERROR, "Embree: " + error);
    impl_->scale = (mesh.max_corner() - mesh.min_corner()).norm();
}

EmbreeSolid::~EmbreeSolid() {
    const std::lock_guard lock(embree_setup_mutex());
    for (RTCScene scene : impl_->scenes) rtcReleaseScene(scene);
    if (impl_->device) rtcReleaseDevice(impl_->device);
}

bool EmbreeSolid::odd_crossings(const void *scene, const Eigen::Vector3d &p,
                                const Eigen::Vector3d &dir) const {
    // Single precision BVH: step past each hit by a small fraction of the
    // mesh size so that a hit is not found twice.
    const float step = static_cast<float>(1e-7 * impl_->scale + 1e-9);
    const float org[3] = {static_cast<float>(p.x()), static_cast<float>(p.y()),
                          static_cast<float>(p.z())};
    const float to[3] = {static_cast<float>(dir.x()), static_cast<float>(dir.y()),
                         static_cast<float>(dir.z())};
    // Debian's Embree keeps its assertions: a ray whose origin or direction
    // is not finite in single precision aborts the host inside rtcIntersect1
    // (a malformed OBJ through the union boundary, found by fuzz_slice).
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(org[k]) || !std::isfinite(to[k]))
            throw Error(ENV_ERROR, "mesh: an inside-or-outside query at a point that is not "
                                   "finite in single precision (" +
                                       std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
                                       std::to_string(p.z()) + ")");
    float tnear = 0.0f;
    bool odd = false;
    for (int guard = 0; guard < 100000; ++guard) {
        RTCIntersectContext ctx;
        rtcInitIntersectContext(&ctx);
        RTCRayHit rh{};
        rh.ray.org_x = org[0], rh.ray.org_y = org[1], rh.ray.org_z = org[2];
        rh.ray.dir_x = to[0], rh.ray.dir_y = to[1], rh.ray.dir_z = to[2];
        rh.ray.tnear = tnear;
        rh.ray.tfar = std::numeric_limits<float>::infinity();
        rh.ray.mask = 0xFFFFFFFFu;
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(static_cast<RTCScene>(const_cast<void *>(scene)), &ctx, &rh);
        if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) break;
        odd = !odd;
        tnear = rh.ray.tfar + step;
        if (!std::isfinite(tnear)) break; // a ray's tnear must be finite too
    }
    return odd;
}

bool EmbreeSolid::inside(const Eigen::Vector3d &p) const {
    static const Eigen::Vector3d dirs[3] = {Eigen::Vector3d(0.5773, 0.6172, 0.5345).normalized(),
                                            Eigen::Vector3d(-0.7071, 0.3015, -0.6396).normalized(),
                                            Eigen::Vector3d(0.1104, -0.8729, 0.4752).normalized()};
    // Two rays that agree decide the vote: the third is cast only to break
    // a tie (a third of the rays, the same answers).
    int votes = 0;
    for (int k = 0; k < 3; ++k) {
        votes += std::any_of(impl_->scenes.begin(), impl_->scenes.end(),
                             [&](RTCScene s) { return odd_crossings(s, p, dirs[k]); });
        if (votes >= 2 || votes + (2 - k) < 2) break;
    }
    return votes >= 2;
}

} // namespace undertow::waves
