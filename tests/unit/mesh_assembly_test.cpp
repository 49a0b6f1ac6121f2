// A vehicle from several mesh files: the REMUS hull with its fin shipped as a
// file of its own and posed four times must be the REMUS that the generator
// writes as one mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "undertow/sdk/error.hpp"
#include "undertow/waves/mesh_assembly.hpp"
#include "undertow/waves/waves_config.hpp"

using namespace undertow::waves;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string four_fins(const std::string &extra, bool from_files = true) {
    std::string parts;
    const char *rolls[] = {"-90", "0", "90", "180"};
    for (int i = 0; i < 4; ++i)
        parts += std::string(i ? "," : "") +
                 // Two from the committed file, two built in: the same fin.
                 "{\"mesh\": \"" +
                 (from_files && i % 2 ? "remus100_fin.stl" : "builtin:remus100_fin") +
                 "\", \"position_m\": [-0.66, 0, 0], \"rpy_deg\": [" + rolls[i] + ", 0, 0]}";
    return "{\"mesh\": \"builtin:remus100_hull\", \"data_dir\": \"" UNDERTOW_SOURCE_DIR
           "/meshes\", \"appendages\": [" +
           parts + "]" + extra + "}";
}

VehicleBody build(const std::string &json) {
    const undertow::Config c = undertow::Config::parse(json);
    WavesSetup s = read_waves_config(c);
    c.check_all_keys_used();
    return build_vehicle(s);
}

std::string config_error(const std::string &json) {
    try {
        build(json);
    } catch (const undertow::Error &e) {
        return e.what();
    }
    return "";
}

// The largest gap between the two models' total loads over frequencies,
// headings and speeds, relative to the largest load of that mode.
double worst_gap(const StripModel &a, const StripModel &b) {
    std::array<double, 6> largest{}, gap{};
    for (double omega : {0.6, 1.5, 3.0})
        for (double heading_deg : {0.0, 45.0, 90.0, 150.0})
            for (double speed : {0.0, 1.5}) {
                const WaveCondition c{omega, heading_deg * kPi / 180, speed, 2.0};
                const TransferTerms ta = a.transfer(c), tb = b.transfer(c);
                for (int j = 0; j < 6; ++j) {
                    largest[j] = std::max(largest[j], std::abs(ta.total[j]));
                    gap[j] = std::max(gap[j], std::abs(ta.total[j] - tb.total[j]));
                }
            }
    double worst = 0;
    for (int j : {0, 1, 2, 4, 5}) // roll is rounding on the axisymmetric body
        worst = std::max(worst, gap[j] / largest[j]);
    return worst;
}

} // namespace

TEST(Appendages, APoseTurnsRollPitchYawAboutFixedAxesThenMoves) {
    TriangleMesh part;
    part.vertices = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    part.faces = {{0, 1, 2}};
    TriangleMesh body;
    PartPose pose;
    pose.rpy_rad = {kPi / 2, kPi / 2, 0}; // Ry(90) Rx(90): y -> z -> x
    pose.position_m = {0.5, -1, 2};
    append_posed(body, part, pose);
    ASSERT_EQ(body.vertices.size(), 3u);
    EXPECT_NEAR((body.vertices[1] - Eigen::Vector3d(1.5, -1, 2)).norm(), 0, 1e-12);
    EXPECT_NEAR((body.vertices[0] - Eigen::Vector3d(0.5, -1, 1)).norm(), 0, 1e-12); // x -> -z
    append_posed(body, part, {});
    EXPECT_EQ(body.faces.back(), (std::array<int, 3>{3, 4, 5})); // its own vertices
}

TEST(Appendages, FinFilesPosedOntoTheHullAreTheRemusMeshedAsOne) {
    const VehicleBody parts = build(four_fins(", \"corrections\": \"none\""));
    const VehicleBody whole = build(R"({"mesh": "builtin:remus100", "corrections": "none"})");
    EXPECT_EQ(parts.mesh_report.closed_parts, 5u);
    // Two fins come from a binary STL, which stores single precision.
    EXPECT_NEAR(parts.mesh_report.volume_m3 / whole.mesh_report.volume_m3, 1.0, 1e-7);
    ASSERT_EQ(parts.model->fins().size(), 4u);
    ASSERT_EQ(whole.model->fins().size(), 4u);
    // The cuts are the same planes through the same geometry: the strips
    // agree to the file's single precision.
    EXPECT_LT(worst_gap(*whole.model, *parts.model), 1e-6);
}

TEST(Appendages, TheThreeDimensionalCorrectionsSeeTheSameBody) {
    // In double precision (the built-in fin) the posed parts are the one
    // mesh's faces in its order, so the 3-D panels and solution are the
    // same. (From the single-precision STL the panel grouping breaks some
    // ties differently and the 3-D loads move by up to 0.5 % at 3000
    // panels: docs/meshes.md.)
    const std::string coarse = ", \"flow_panels\": 800";
    const VehicleBody parts = build(four_fins(coarse, false));
    const VehicleBody whole = build(R"({"mesh": "builtin:remus100")" + coarse + "}");
    EXPECT_LT(worst_gap(*whole.model, *parts.model), 1e-9);
}

TEST(Appendages, BadPartsAreErrorsNamingTheKeyOrTheFile) {
    const std::string hull = R"({"mesh": "builtin:remus100_hull", "appendages": [)";
    EXPECT_NE(config_error(hull + R"({"position_m": [0, 0, 0]}]})").find("appendages"),
              std::string::npos);
    EXPECT_NE(
        config_error(hull + R"({"mesh": "/nonexistent/fin.stl"}]})").find("/nonexistent/fin.stl"),
        std::string::npos);
    EXPECT_NE(config_error(hull + R"({"mesh": "builtin:remus100_fin", "rpy_deg": [0, 0]}]})")
                  .find("rpy_deg"),
              std::string::npos);
    EXPECT_NE(
        config_error(hull + R"({"mesh": "builtin:remus100_fin", "pose": [0, 0]}]})").find("pose"),
        std::string::npos); // an unknown key, not ignored
    std::string many;
    for (int i = 0; i < 65; ++i)
        many += std::string(i ? "," : "") + R"({"mesh": "builtin:remus100_fin"})";
    EXPECT_NE(config_error(hull + many + "]}").find("64"), std::string::npos);
}
