// mesh2forces --export: the written SDF loads with libsdformat 12 (the
// parser Gazebo Sim uses) and holds the 3-D solution's numbers with the
// signs of each simulator's convention.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <sdf/sdf.hh>

namespace {

std::string run(const std::string &args) {
    const std::string cmd = std::string(UNDERTOW_MESH2FORCES_EXE) + " " + args;
    FILE *p = popen(cmd.c_str(), "r");
    std::string out;
    char buf[4096];
    while (p && fgets(buf, sizeof buf, p)) out += buf;
    const int st = p ? pclose(p) : -1;
    EXPECT_EQ(st, 0) << cmd;
    return out;
}

sdf::ElementPtr plugin_of(const std::string &file) {
    sdf::Root root;
    const sdf::Errors errors = root.Load(file);
    for (const auto &e : errors) ADD_FAILURE() << file << ": " << e.Message();
    if (!errors.empty() || !root.Model()) return nullptr;
    return root.Model()->Element()->GetElement("plugin");
}

// The reference: the same mesh's radiation matrices from --radiation --json.
nlohmann::json radiation(const std::string &omega) {
    return nlohmann::json::parse(
        run("builtin:remus100 --radiation --json --quiet --omega " + omega))["radiation"];
}

const std::filesystem::path dir =
    std::filesystem::temp_directory_path() / ("undertow_sdf_export_" + std::to_string(getpid()));

} // namespace

TEST(SdfExport, GazeboHydrodynamicsHoldsFossensDerivativesOfTheAddedMass) {
    std::filesystem::create_directories(dir);
    const std::string file = (dir / "gz.sdf").string();
    run("builtin:remus100 --quiet --force --export gz-hydrodynamics --export-name remus100 "
        "--export-file " +
        file);
    const sdf::ElementPtr p = plugin_of(file);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->Get<std::string>("filename"), "ignition-gazebo-hydrodynamics-system");
    EXPECT_EQ(p->GetElement("link_name")->Get<std::string>(), "base_link");
    const nlohmann::json r = radiation("1");
    const auto &a = r["added_mass_infinite"];
    const char *names[6] = {"xDotU", "yDotV", "zDotW", "kDotP", "mDotQ", "nDotR"};
    for (int i = 0; i < 6; ++i) {
        const double written = p->GetElement(names[i])->Get<double>();
        const double A = a[i][i].get<double>();
        EXPECT_NEAR(written, -A, 1e-8 * std::fabs(A)) << names[i];
        EXPECT_LT(written, 0) << names[i] << ": a body that resists has a negative derivative";
    }
    // A(inf) has no wave damping.
    EXPECT_EQ(p->GetElement("zW")->Get<double>(), 0.0);
    std::filesystem::remove_all(dir);
}

TEST(SdfExport, UuvFossenHoldsTheWholeAddedMassAndTheWaveDampingAtOmega) {
    std::filesystem::create_directories(dir);
    const std::string file = (dir / "uuv.sdf").string();
    run("builtin:remus100 --quiet --force --export uuv-fossen --export-omega 2 --export-file " +
        file);
    const sdf::ElementPtr p = plugin_of(file);
    ASSERT_TRUE(p);
    const sdf::ElementPtr link = p->GetElement("link");
    ASSERT_TRUE(link);
    EXPECT_EQ(link->Get<std::string>("name"), "base_link");
    const sdf::ElementPtr model = link->GetElement("hydrodynamic_model");
    EXPECT_EQ(model->GetElement("type")->Get<std::string>(), "fossen");
    auto numbers = [](const sdf::ElementPtr &e) {
        std::istringstream in(e->GetValue()->GetAsString());
        std::vector<double> v;
        for (double x; in >> x;) v.push_back(x);
        return v;
    };
    const std::vector<double> am = numbers(model->GetElement("added_mass"));
    const std::vector<double> lin = numbers(model->GetElement("linear_damping"));
    ASSERT_EQ(am.size(), 36u);
    ASSERT_EQ(lin.size(), 6u);
    const nlohmann::json r = radiation("2")["points"][0];
    for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 6; ++j) {
            const double A = r["added_mass"][i][j].get<double>();
            EXPECT_NEAR(am[static_cast<size_t>(6 * i + j)], A, 1e-8 * std::fabs(A) + 1e-15)
                << i << "," << j;
        }
        const double B = r["damping"][i][i].get<double>();
        EXPECT_NEAR(lin[static_cast<size_t>(i)], -B, 1e-8 * std::fabs(B) + 1e-15) << i;
    }
    EXPECT_GT(am[0], 0) << "UUV Simulator reads M_A, positive";
    EXPECT_LT(lin[2], 0) << "and the damping as Fossen's derivative, negative";
    std::filesystem::remove_all(dir);
}
