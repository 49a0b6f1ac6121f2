#include <deque>
#include <mutex>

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
    auto flow = std::make_shared<const PotentialFlow3d>(mesh, skip_face, density, max_panels);
    std::lock_guard lock(mutex);
    kept.emplace_front(std::move(key), flow);
    if (kept.size() > kKept) kept.pop_back();
    return flow;
}

} // namespace undertow::waves
