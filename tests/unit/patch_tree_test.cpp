// A panel's tree of clusters against the sum over its faces it replaces.
#include <gtest/gtest.h>

#include <cmath>

#include "bodies.hpp"
#include "mesh/builtin_meshes.hpp"
#include "panel/panel_patches.hpp"
#include "panel/source_triangle.hpp"

using namespace undertow::waves;

namespace {

// The sphere of the tests, 0.5 m, 12 096 faces, in 400 patches of about 30
// faces: panels as finely meshed as a CAD export would make them at the
// convergence check's half of 3000 panels.
struct Fine {
    TriangleMesh mesh = mesh_from_soup(undertow::meshes::sphere(0.5, 96, 64));
    std::vector<Patch> patches;
    Fine() {
        std::vector<int> all(mesh.faces.size());
        for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
        patches = group_patches(mesh, all, 400);
    }
};

SourceInfluence face_by_face(const TriangleMesh &mesh, const Patch &p, const Eigen::Vector3d &x,
                             int on_face) {
    SourceInfluence sum;
    for (int f : p.faces) {
        const auto &t = mesh.faces[static_cast<size_t>(f)];
        const SourceInfluence s = source_triangle(mesh.vertices[t[0]], mesh.vertices[t[1]],
                                                  mesh.vertices[t[2]], x, f == on_face);
        sum.potential += s.potential;
        sum.velocity += s.velocity;
    }
    return sum;
}

} // namespace

TEST(PatchTree, ItsClustersGiveTheFaceByFaceSourceNearAndOnThePanel) {
    const Fine fine;
    const Patch &p = fine.patches[7];
    ASSERT_GT(p.faces.size(), 20u);
    double worst_phi = 0, worst_v = 0;
    // Points along the normal from 0.05 to 3.9 panel radii (the panel itself
    // is one source beyond 4), and on the panel at its collocation face.
    for (double h : {0.05, 0.2, 0.5, 1.0, 2.0, 3.0, 3.9}) {
        const Eigen::Vector3d x = p.centroid + h * p.radius * p.normal;
        const SourceInfluence t = p.tree.source_at(fine.mesh, x, -1, std::nullopt);
        const SourceInfluence f = face_by_face(fine.mesh, p, x, -1);
        worst_phi =
            std::max(worst_phi, std::fabs(t.potential - f.potential) / std::fabs(f.potential));
        worst_v = std::max(worst_v, (t.velocity - f.velocity).norm() / f.velocity.norm());
    }
    const SourceInfluence t =
        p.tree.source_at(fine.mesh, p.collocation, p.collocation_face, std::nullopt);
    const SourceInfluence f = face_by_face(fine.mesh, p, p.collocation, p.collocation_face);
    worst_phi = std::max(worst_phi, std::fabs(t.potential - f.potential) / std::fabs(f.potential));
    // A cluster is one source beyond four of its radii, where its
    // quadrupole is a few per cent of it, as the whole panel is beyond four
    // of its own. Measured: at most 0.33 % in the potential and 0.95 % in
    // the velocity (at 2 panel radii); on the panel and within half a radius
    // every cluster is opened and the sums agree to 1e-15.
    EXPECT_LT(worst_phi, 0.01);
    EXPECT_LT(worst_v, 0.02);
}

TEST(PatchTree, ItsImageIsTheMirroredPanelsSource) {
    const Fine fine;
    const Patch &p = fine.patches[3];
    const double plane = 0.8;
    TriangleMesh mirrored = fine.mesh;
    for (auto &v : mirrored.vertices) v.z() = 2 * plane - v.z();
    for (auto &t : mirrored.faces) std::swap(t[1], t[2]);
    const PatchTree image_tree(mirrored, p.faces);
    for (double h : {0.3, 1.0, 3.0}) {
        const Eigen::Vector3d x = p.centroid + h * p.radius * p.normal;
        const SourceInfluence a = p.tree.source_at(fine.mesh, x, -1, plane);
        const SourceInfluence b = image_tree.source_at(mirrored, x, -1, std::nullopt);
        EXPECT_NEAR(a.potential, b.potential, 1e-12 * std::fabs(b.potential)) << h;
        EXPECT_LT((a.velocity - b.velocity).norm(), 1e-12 * b.velocity.norm()) << h;
    }
}

TEST(PatchTree, ItsSamplesAreTheFacesOfASmallPanelAndClustersOfALargeOne) {
    const Fine fine;
    std::vector<int> all(fine.mesh.faces.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    const std::vector<Patch> small = group_patches(fine.mesh, all, 2000); // 6 faces each
    for (const std::vector<Patch> *set : {&small, &fine.patches})
        for (const Patch &p : *set) {
            const auto &samples = p.tree.samples();
            ASSERT_EQ(samples.size(), std::min<size_t>(p.faces.size(), PatchTree::kSamples));
            Eigen::Vector3d normal = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
            size_t single = 0;
            for (const PatchTree::Sample &s : samples) {
                normal += s.area_normal, moment += s.area_moment;
                single += s.face >= 0 ? 1 : 0;
            }
            // A small panel's samples are its faces; a large one's are clusters.
            if (p.faces.size() <= PatchTree::kSamples)
                EXPECT_EQ(single, p.faces.size());
            else
                EXPECT_LT(single, samples.size());
            // Together they stand for the whole panel.
            EXPECT_LT((normal - p.area_normal).norm(), 1e-12 * p.area);
            EXPECT_LT((moment - p.area_moment).norm(), 1e-12 * p.area);
        }
}
