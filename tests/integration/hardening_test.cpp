// Regressions for defects found from outside (issue 18 of the tracker), each
// failing before its fix: the boundary counts buffers in bytes, validates
// before it allocates, evaluates a batch with bad points without copying
// it, and lets no non-finite number leave with a status below ERROR.
#include <gtest/gtest.h>

#include <dlfcn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "undertow/loader.h"

namespace {

struct Env {
    undertow_env *e = nullptr;
    Env(const char *plugin, const char *config) {
        EXPECT_EQ(undertow_env_open(plugin, config, nullptr, &e), ENV_OK)
            << undertow_last_error(nullptr);
    }
    ~Env() { undertow_env_destroy(e); }
};

constexpr const char *kSmallWaves =
    R"({"strips": 10, "sea": {"spectrum": "regular", "omega_rad_s": 1.0, "amplitude_m": 0.5}})";

long peak_rss_kib() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;
}

std::string message(const Env &env) { return undertow_last_error(env.e); }

} // namespace

// Item 14: n = SIZE_MAX / 24 + 1 passed a guard that counted doubles, and the
// byte count wrapped.
TEST(Hardening, PointCountIsCheckedInBytes) {
    Env env("uniform", "{}");
    double xyz[3] = {0, 0, -1}, uvw[3];
    const size_t n = std::numeric_limits<size_t>::max() / 24 + 1;
    EXPECT_EQ(undertow_env_current_eval(env.e, 0.0, n, xyz, uvw), ENV_ERROR);
    EXPECT_NE(message(env).find("overflows"), std::string::npos) << message(env);
    double grad[4];
    EXPECT_EQ(undertow_env_current_gradient(env.e, 0.0, std::numeric_limits<size_t>::max() / 32 + 1,
                                            xyz, grad),
              ENV_ERROR);
}

// Item 7: env_wave_kinematics allocated 6n doubles before it looked at t.
TEST(Hardening, KinematicsChecksTimeBeforeAnything) {
    Env env("waves", kSmallWaves);
    double xyz[3] = {0, 0, -2}, vel[3], acc[3];
    const long before = peak_rss_kib();
    EXPECT_EQ(undertow_env_wave_kinematics(env.e, std::nan(""), size_t(1) << 40, xyz, vel, acc),
              ENV_ERROR);
    EXPECT_NE(message(env).find("not finite"), std::string::npos) << message(env);
    EXPECT_LT(peak_rss_kib() - before, 16 * 1024);
}

// Item 7: one NaN point in a batch copied the whole batch (its points and
// results); now the good points go through in bounded chunks.
TEST(Hardening, OneBadPointCopiesNoBatch) {
    Env env("uniform", R"({"velocity": [0.5, -0.25, 0]})");
    const size_t n = 4000000; // 96 MB in, 96 MB out
    std::vector<double> xyz(3 * n, -1.0), uvw(3 * n, 0.0);
    xyz[3 * 1234] = std::nan("");
    const long before = peak_rss_kib();
    EXPECT_EQ(undertow_env_current_eval(env.e, 0.0, n, xyz.data(), uvw.data()), ENV_DISCARD);
    const long grown_kib = peak_rss_kib() - before;
    EXPECT_LT(grown_kib, 32 * 1024) << "the call raised the peak by " << grown_kib / 1024 << " MiB";
    EXPECT_TRUE(std::isnan(uvw[3 * 1234]));
    EXPECT_EQ(uvw[0], 0.5);
    EXPECT_EQ(uvw[3 * (n - 1) + 1], -0.25);
    EXPECT_NE(message(env).find("1 of 4000000 points"), std::string::npos) << message(env);
}

// Item 11: a surge speed of 1e308 gave a NaN wrench with ENV_OK.
TEST(Hardening, AnAbsurdBodyStateIsAnErrorNotANaNWrench) {
    Env env("waves", kSmallWaves);
    env_body_state b{};
    b.struct_size = sizeof b;
    b.position[2] = -2;
    b.orientation[0] = 1;
    b.linear_velocity[0] = 1e308;
    double w[6];
    EXPECT_EQ(undertow_env_wave_eval(env.e, 1.0, &b, w), ENV_ERROR);
    EXPECT_NE(message(env).find("out of range"), std::string::npos) << message(env);
    b.linear_velocity[0] = 2.0;
    EXPECT_LE(undertow_env_wave_eval(env.e, 1.0, &b, w), ENV_WARNING) << message(env);
    for (double x : w) EXPECT_TRUE(std::isfinite(x));
}

// Item 18: the code capped a sea at 65536 components where the documents say
// 2048 (8192 took 95 s to build).
TEST(Hardening, SeaComponentsAreCappedAtTheDocumented2048) {
    undertow_env *e = nullptr;
    EXPECT_EQ(undertow_env_open("waves",
                                R"({"strips": 10, "sea": {"spectrum": "jonswap", "frequencies": 64,
                                    "directions": 64}})",
                                nullptr, &e),
              ENV_ERROR);
    EXPECT_EQ(e, nullptr);
    EXPECT_NE(std::string(undertow_last_error(nullptr)).find("limit of 2048"), std::string::npos)
        << undertow_last_error(nullptr);
}

// Item 1: grid sources nested through "fallback" some 6000 deep overflowed the
// stack in env_create (300 was enough on a 512 KiB thread).
TEST(Hardening, DeepNestingIsRefusedAtTheDoor) {
    std::string config = R"({"type": "uniform"})";
    for (int i = 0; i < 300; ++i)
        config = R"({"type": "grid", "path": "x.nc", "outside": "fallback", "fallback": )" +
                 config + "}";
    config = R"({"sources": [)" + config + "]}";
    undertow_env *e = nullptr;
    EXPECT_EQ(undertow_env_open("currents", config.c_str(), nullptr, &e), ENV_ERROR);
    EXPECT_NE(std::string(undertow_last_error(nullptr)).find("nests deeper than 32"),
              std::string::npos)
        << undertow_last_error(nullptr);
}

// Item 19: a key given twice was resolved silently (the last won).
TEST(Hardening, ADuplicateKeyIsAnError) {
    undertow_env *e = nullptr;
    EXPECT_EQ(undertow_env_open("uniform", R"({"velocity": [1, 0, 0], "velocity": [0, 1, 0]})",
                                nullptr, &e),
              ENV_ERROR);
    EXPECT_NE(std::string(undertow_last_error(nullptr)).find("'velocity' appears twice"),
              std::string::npos)
        << undertow_last_error(nullptr);
}

// Item 13: env_last_error's slots were evicted first in, first out after 16
// other models, so the pointer it gave was freed; now the 64 least recently
// used go, and a model in use keeps its message.
TEST(Hardening, LastErrorKeepsTheMessagesOfTheModelsInUse) {
    void *h = dlopen(UNDERTOW_PLUGIN_DIR "/libundertow_uniform.so", RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(h, nullptr) << dlerror();
    auto create = reinterpret_cast<env_create_TYPE>(dlsym(h, "env_create"));
    auto destroy = reinterpret_cast<env_destroy_TYPE>(dlsym(h, "env_destroy"));
    auto eval = reinterpret_cast<env_current_eval_TYPE>(dlsym(h, "env_current_eval"));
    auto last_error = reinterpret_cast<env_last_error_TYPE>(dlsym(h, "env_last_error"));
    std::vector<env_model *> models(40, nullptr);
    for (auto &m : models) ASSERT_EQ(create("{}", nullptr, &m), ENV_OK);
    double xyz[3] = {0, 0, -1}, uvw[3];
    EXPECT_EQ(eval(models[0], std::nan(""), 1, xyz, uvw), ENV_ERROR);
    const char *kept = last_error(models[0]);
    const std::string said = kept;
    ASSERT_NE(said.find("not finite"), std::string::npos) << said;
    for (size_t i = 1; i < models.size(); ++i) {
        EXPECT_EQ(eval(models[i], std::nan(""), 1, xyz, uvw), ENV_ERROR);
        EXPECT_EQ(std::string(last_error(models[0])), said) << "after " << i << " other models";
    }
    EXPECT_EQ(std::string(kept), said); // the same storage, never freed meanwhile
    for (auto *m : models) destroy(m);
    dlclose(h);
}

// Item 2: the PLY guard looked at the file name, assimp at the content: a
// malformed PLY header named x.dat, x.Ply or x hung env_create for ever.
TEST(Hardening, APlyHeaderIsCheckedWhateverTheFileIsCalled) {
    std::ifstream in(UNDERTOW_SOURCE_DIR "/tests/fuzz/corpus/mesh/regression-ply-header-hang",
                     std::ios::binary);
    ASSERT_TRUE(in);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    bytes.erase(0, 1); // the fuzzer's format byte
    const auto dir =
        std::filesystem::temp_directory_path() / ("undertow_hardening_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    for (const char *name : {"x.dat", "x.Ply", "x"}) {
        const std::string path = (dir / name).string();
        std::ofstream(path, std::ios::binary) << bytes;
        const std::string config = R"({"mesh": ")" + path + R"(", "strips": 10})";
        undertow_env *e = nullptr;
        EXPECT_EQ(undertow_env_open("waves", config.c_str(), nullptr, &e), ENV_ERROR) << name;
        EXPECT_NE(std::string(undertow_last_error(nullptr)).find("PLY"), std::string::npos)
            << name << ": " << undertow_last_error(nullptr);
    }
    std::filesystem::remove_all(dir);
}

// Item 3: a FIFO blocked a reader for ever and /dev/zero filled memory. Every
// file a configuration names goes through one door that lets only a regular
// file of bounded size in, and says what the path is instead.
TEST(Hardening, EveryFileDoorRefusesFifosDevicesAndFolders) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("undertow_doors_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    const std::string fifo = (dir / "pipe").string();
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    const struct {
        const char *plugin, *config, *words;
    } doors[] = {
        {"currents", R"({"sources": [{"type": "grid", "file": "PATH"}]})", "NetCDF file"},
        {"currents", R"({"sources": [{"type": "grid", "file": "PATH", "format": "csv"}]})",
         "CSV file"},
        {"currents", R"({"sources": [{"type": "station", "file": "PATH"}]})", "station file"},
        {"waves", R"({"mesh": "PATH", "strips": 10})", "mesh"},
        // Issue 25, item 9: a FIFO waited 20 s and was called damaged.
        {"waves", R"({"model": "database", "database": {"format": "capytaine", "path": "PATH"}})",
         "BEM database"},
    };
    for (const auto &door : doors)
        for (const std::string &path : {fifo, std::string("/dev/zero"), dir.string()}) {
            std::string config = door.config;
            config.replace(config.find("PATH"), 4, path);
            undertow_env *e = nullptr;
            EXPECT_EQ(undertow_env_open(door.plugin, config.c_str(), nullptr, &e), ENV_ERROR)
                << config;
            const std::string m = undertow_last_error(nullptr);
            EXPECT_NE(m.find(door.words), std::string::npos) << m;
            const char *kind = path == fifo ? "pipe" : path == dir.string() ? "folder" : "device";
            EXPECT_NE(m.find(kind), std::string::npos) << m;
            undertow_env_destroy(e);
        }
    std::filesystem::remove_all(dir);
}

// Item 4: the 2e6 vortex limit held per source, so 500 vortex sources took
// 7.6 GB, and the number of sources had no limit (10^6 uniform sources: 2 GB,
// 71 s). One budget for the whole model, fallbacks included, counted before
// anything is built.
TEST(Hardening, OneBudgetHoldsForAllSourcesOfAModel) {
    const std::string big =
        R"({"type": "vortex", "config": {"vortices_per_layer": 100000, "layers": 15}})";
    std::string nested = big;
    for (int i = 0; i < 3; ++i)
        nested = R"({"type": "grid", "file": "x.nc", "outside": "fallback", "fallback": )" +
                 nested + "}";
    std::string many = R"({"sources": [)";
    for (int i = 0; i < 2000; ++i) many += std::string(i ? ", " : "") + R"({"type": "uniform"})";
    many += "]}";
    const long before = peak_rss_kib();
    const struct {
        std::string config;
        const char *words;
    } cases[] = {
        {R"({"sources": [)" + big + ", " + big + "]}", "3000000 vortices"},
        {R"({"sources": [)" + nested + ", " + big + "]}", "3000000 vortices"},
        {many, "2000 sources, more than the limit of 1024"},
    };
    for (const auto &c : cases) {
        undertow_env *e = nullptr;
        EXPECT_EQ(undertow_env_open("currents", c.config.c_str(), nullptr, &e), ENV_ERROR);
        EXPECT_NE(std::string(undertow_last_error(nullptr)).find(c.words), std::string::npos)
            << undertow_last_error(nullptr);
        undertow_env_destroy(e);
    }
    // Refused before a vortex was drawn: 3e6 vortices would take about 200 MB.
    EXPECT_LT(peak_rss_kib() - before, 100 * 1024);
}

// Issue 25, item 0: a 40-line OBJ with malformed vertex lines aborted the
// host inside Embree (a ray with a non-finite origin, from a piece of the
// union boundary with no length). Made, or refused with a message.
TEST(Hardening, AMalformedMeshNeverAbortsTheHost) {
    const std::string mesh =
        std::string(UNDERTOW_SOURCE_DIR) + "/../shared/repro/slice_embree_abort.obj";
    const std::string config =
        R"({"mesh": ")" + mesh + R"(", "strips": 27, "corrections": "none"})";
    undertow_env *e = nullptr;
    const env_status st = undertow_env_open("waves", config.c_str(), nullptr, &e);
    EXPECT_TRUE(st == ENV_OK || st == ENV_WARNING || st == ENV_ERROR);
    if (st == ENV_ERROR) {
        EXPECT_NE(std::string(undertow_last_error(nullptr)).find(mesh), std::string::npos);
    }
    undertow_env_destroy(e);
}

// Issue 25, item 7: the triangle limit held per file, so three parts of 10^6
// triangles each ran for minutes. One budget for the hull and all its parts,
// from each file's own count before any is parsed.
TEST(Hardening, OneTriangleBudgetHoldsForTheHullAndAllItsParts) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("undertow_parts_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    const std::string part = (dir / "claims_a_million.stl").string();
    {
        std::ofstream out(part, std::ios::binary);
        const char header[80] = {};
        out.write(header, 80);
        const uint32_t n = 1'000'000;
        out.write(reinterpret_cast<const char *>(&n), 4);
    }
    std::string config = R"({"mesh": "builtin:remus100_hull", "strips": 10, "appendages": [)";
    for (int i = 0; i < 3; ++i)
        config +=
            std::string(i ? ", " : "") + R"({"mesh": ")" + part + R"(", "position_m": [0, 0, 0]})";
    config += "]}";
    undertow_env *e = nullptr;
    EXPECT_EQ(undertow_env_open("waves", config.c_str(), nullptr, &e), ENV_ERROR);
    const std::string m = undertow_last_error(nullptr);
    EXPECT_NE(m.find("declare 3000000 triangles together, more than the limit of 2000000"),
              std::string::npos)
        << m;
    undertow_env_destroy(e);
    std::filesystem::remove_all(dir);
}
