// The loader refuses, with a message, everything that is not a good plugin,
// and the host process survives each case.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "undertow/loader.h"

namespace fs = std::filesystem;

namespace {

std::string open_error(const std::string &what) {
    undertow_plugin *p = reinterpret_cast<undertow_plugin *>(0x1);
    env_status st = undertow_plugin_open(what.c_str(), &p);
    EXPECT_GE(st, ENV_ERROR) << what;
    EXPECT_EQ(p, nullptr);
    return undertow_last_error(nullptr);
}

fs::path scratch(const std::string &name) {
    fs::path d = fs::temp_directory_path() / ("undertow_loader_test_" + std::to_string(getpid()));
    fs::create_directories(d);
    return d / name;
}

} // namespace

TEST(Loader, OpensByPathAndReportsTheHandshake) {
    undertow_plugin *p = nullptr;
    ASSERT_EQ(undertow_plugin_open(UNDERTOW_PLUGIN_DIR "/libundertow_uniform.so", &p), ENV_OK)
        << undertow_last_error(nullptr);
    const env_plugin_info *info = undertow_plugin_get_info(p);
    ASSERT_NE(info, nullptr);
    EXPECT_STREQ(info->plugin_id, "undertow.uniform");
    EXPECT_EQ(info->version, ENV_INTERFACE_VERSION);
    undertow_plugin_close(p);
}

TEST(Loader, OpensByNameFromItsOwnPluginFolder) {
    unsetenv("UNDERTOW_PLUGIN_PATH");
    undertow_plugin *p = nullptr;
    ASSERT_EQ(undertow_plugin_open("uniform", &p), ENV_OK) << undertow_last_error(nullptr);
    EXPECT_NE(std::string(undertow_plugin_path(p)).find("libundertow_uniform.so"),
              std::string::npos);
    undertow_plugin_close(p);
}

TEST(Loader, OpensByNameThroughThePathVariable) {
    fs::path dir = scratch("pp");
    fs::create_directories(dir);
    fs::copy_file(UNDERTOW_PLUGIN_DIR "/libundertow_uniform.so", dir / "libundertow_copied.so",
                  fs::copy_options::overwrite_existing);
    std::string var = "/nonexistent:" + dir.string();
    setenv("UNDERTOW_PLUGIN_PATH", var.c_str(), 1);
    undertow_plugin *p = nullptr;
    EXPECT_EQ(undertow_plugin_open("copied", &p), ENV_OK) << undertow_last_error(nullptr);
    EXPECT_EQ(std::string(undertow_plugin_path(p)), (dir / "libundertow_copied.so").string());
    undertow_plugin_close(p);
    unsetenv("UNDERTOW_PLUGIN_PATH");
}

TEST(Loader, UnknownNameListsWhereItLooked) {
    std::string e = open_error("no_such_plugin");
    EXPECT_NE(e.find("no plugin named \"no_such_plugin\""), std::string::npos) << e;
    EXPECT_NE(e.find("UNDERTOW_PLUGIN_PATH"), std::string::npos) << e;
}

TEST(Loader, RefusesAWrongPath) {
    std::string e = open_error("/definitely/not/here/libundertow_x.so");
    EXPECT_NE(e.find("cannot read file"), std::string::npos) << e;
}

TEST(Loader, RefusesATextFileNamedSo) {
    fs::path f = scratch("libundertow_text.so");
    std::ofstream(f) << "this is not a library\n";
    std::string e = open_error(f.string());
    EXPECT_NE(e.find("not a shared library"), std::string::npos) << e;
}

TEST(Loader, RefusesATruncatedLibrary) {
    fs::path f = scratch("libundertow_cut.so");
    std::ifstream in(UNDERTOW_PLUGIN_DIR "/libundertow_uniform.so", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(f, std::ios::binary).write(bytes.data(), 4096);
    std::string e = open_error(f.string());
    EXPECT_NE(e.find("truncated"), std::string::npos) << e;
}

TEST(Loader, RefusesALibraryForAnotherArchitecture) {
    fs::path f = scratch("libundertow_arm.so");
    std::ifstream in(UNDERTOW_PLUGIN_DIR "/libundertow_uniform.so", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    bytes[18] = static_cast<char>(183); // e_machine = EM_AARCH64
    bytes[19] = 0;
    std::ofstream(f, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::string e = open_error(f.string());
    EXPECT_NE(e.find("another architecture"), std::string::npos) << e;
}

TEST(Loader, RefusesALibraryWithoutEntryPoints) {
    // libundertow.so itself is a fine library, but not a plugin.
    std::string e = open_error(std::string(UNDERTOW_PLUGIN_DIR) + "/../libundertow.so");
    EXPECT_NE(e.find("is not an Undertow plugin: missing env_get_info"), std::string::npos) << e;
}

TEST(Loader, RefusesAPluginMissingOneSymbol) {
    std::string e = open_error(UNDERTOW_BAD_PLUGIN_DIR "/libmissing_symbol.so");
    EXPECT_NE(e.find("missing env_wave_eval"), std::string::npos) << e;
}

TEST(Loader, RefusesAnInterfaceVersionOutsideTheOfferedRange) {
    std::string e = open_error(UNDERTOW_BAD_PLUGIN_DIR "/libversion_out_of_range.so");
    EXPECT_NE(e.find("answered interface version 9.0"), std::string::npos) << e;
}

TEST(Loader, ContainsAPluginThatThrowsInEveryEntryPoint) {
    undertow_plugin *p = nullptr;
    ASSERT_EQ(undertow_plugin_open(UNDERTOW_BAD_PLUGIN_DIR "/libthrows_everywhere.so", &p), ENV_OK)
        << undertow_last_error(nullptr);
    undertow_env *env = nullptr;
    ASSERT_EQ(undertow_env_create(p, "{}", nullptr, &env), ENV_OK);
    double xyz[3] = {0, 0, 0}, uvw[3];
    EXPECT_EQ(undertow_env_current_eval(env, 0.0, 1, xyz, uvw), ENV_ERROR);
    EXPECT_NE(std::string(undertow_last_error(env)).find("threw"), std::string::npos);
    env_body_state body{};
    body.struct_size = sizeof(body);
    body.orientation[0] = 1;
    double w[6];
    EXPECT_EQ(undertow_env_wave_eval(env, 0.0, &body, w), ENV_ERROR);
    undertow_env *second = nullptr;
    EXPECT_EQ(undertow_env_create(p, nullptr, nullptr, &second), ENV_ERROR);
    EXPECT_EQ(second, nullptr);
    undertow_env_destroy(env); // its env_destroy throws too; contained
    undertow_plugin_close(p);
}

TEST(Loader, NullArgumentsAreErrors) {
    EXPECT_EQ(undertow_plugin_open("uniform", nullptr), ENV_ERROR);
    undertow_plugin *p = nullptr;
    EXPECT_EQ(undertow_plugin_open(nullptr, &p), ENV_ERROR);
    undertow_env *e = nullptr;
    EXPECT_EQ(undertow_env_create(nullptr, "{}", nullptr, &e), ENV_ERROR);
    EXPECT_EQ(undertow_env_current_eval(nullptr, 0, 0, nullptr, nullptr), ENV_ERROR);
    EXPECT_NE(std::string(undertow_last_error(nullptr)).find("env is NULL"), std::string::npos);
    undertow_env_destroy(nullptr);
    undertow_plugin_close(nullptr);
}

TEST(Loader, EnvKeepsThePluginLoadedAfterClose) {
    undertow_env *env = nullptr;
    ASSERT_EQ(undertow_env_open("uniform", R"({"velocity": [1, 2, 3]})", nullptr, &env), ENV_OK)
        << undertow_last_error(nullptr);
    double xyz[3] = {0, 0, -1}, uvw[3];
    ASSERT_EQ(undertow_env_current_eval(env, 0.0, 1, xyz, uvw), ENV_OK);
    EXPECT_EQ(uvw[2], 3.0);
    undertow_env_destroy(env);
}

TEST(Loader, CreateFailurePassesThePluginMessageOn) {
    undertow_env *env = nullptr;
    EXPECT_EQ(undertow_env_open("uniform", R"({"speed": 1})", nullptr, &env), ENV_ERROR);
    EXPECT_EQ(env, nullptr);
    EXPECT_NE(std::string(undertow_last_error(nullptr)).find("'speed' is unknown"),
              std::string::npos)
        << undertow_last_error(nullptr);
}

// One error store: the message is always that of the call that failed last on
// this env, whether the loader or the plugin refused it, and envs keep theirs apart.
TEST(Loader, LastErrorIsTheLatestFailureOnThatEnv) {
    undertow_plugin *p = nullptr;
    ASSERT_EQ(undertow_plugin_open(UNDERTOW_BAD_PLUGIN_DIR "/libold_interface.so", &p), ENV_OK)
        << undertow_last_error(nullptr);
    undertow_env *a = nullptr, *b = nullptr;
    ASSERT_EQ(undertow_env_create(p, "{}", nullptr, &a), ENV_OK);
    ASSERT_EQ(undertow_env_create(p, "{}", nullptr, &b), ENV_OK);
    EXPECT_STREQ(undertow_last_error(a), "");
    double xyz[3] = {0, 0, -1}, out[4];
    EXPECT_EQ(undertow_env_current_eval(a, 0.0, 1, xyz, out), ENV_ERROR);
    EXPECT_STREQ(undertow_last_error(a), "old plugin: no currents here");
    EXPECT_EQ(undertow_env_current_gradient(a, 0.0, 1, xyz, out), ENV_ERROR);
    EXPECT_NE(std::string(undertow_last_error(a)).find("interface 1.0"), std::string::npos)
        << undertow_last_error(a);
    EXPECT_STREQ(undertow_last_error(b), "");
    EXPECT_EQ(undertow_env_current_eval(b, 0.0, 1, xyz, out), ENV_ERROR);
    EXPECT_STREQ(undertow_last_error(b), "old plugin: no currents here");
    EXPECT_NE(std::string(undertow_last_error(a)).find("interface 1.0"), std::string::npos);
    // The newest call on an old plugin: refused by the loader, never a call
    // through a symbol the plugin does not have.
    env_wave_condition c{sizeof(env_wave_condition), 0, 1.0, 0.0, 0.0, 2.0};
    double mean[6];
    EXPECT_EQ(undertow_env_wave_mean_load(b, &c, mean), ENV_ERROR);
    EXPECT_NE(std::string(undertow_last_error(b)).find("has no wave_mean_load"), std::string::npos)
        << undertow_last_error(b);
    undertow_env_destroy(a);
    undertow_env_destroy(b);
    undertow_plugin_close(p);
}

// Issue 18 item 16: a bare "x.so" was checked in the working folder but
// opened by dlopen through the library search path, another file. Now the
// checked file is opened, by its absolute path.
TEST(Loader, ABareSoNameOpensTheFileThatWasChecked) {
    const fs::path dir = scratch("bare");
    fs::create_directories(dir);
    fs::copy_file(UNDERTOW_PLUGIN_DIR "/libundertow_uniform.so", dir / "libbare_uniform.so",
                  fs::copy_options::overwrite_existing);
    const fs::path before = fs::current_path();
    fs::current_path(dir);
    undertow_plugin *p = nullptr;
    EXPECT_EQ(undertow_plugin_open("libbare_uniform.so", &p), ENV_OK)
        << undertow_last_error(nullptr);
    if (p) {
        EXPECT_EQ(std::string(undertow_plugin_path(p)), (dir / "libbare_uniform.so").string());
    }
    undertow_plugin_close(p);
    fs::current_path(before);
}

// Issue 18 item 16: a folder called libundertow_X.so early in the path
// stopped the search; 10^5 path entries made a 5 MB message.
TEST(Loader, TheSearchPassesOverFoldersAndItsMessageStaysShort) {
    const fs::path decoy = scratch("decoy"), real = scratch("real");
    fs::create_directories(decoy / "libundertow_searched.so");
    fs::create_directories(real);
    fs::copy_file(UNDERTOW_PLUGIN_DIR "/libundertow_uniform.so", real / "libundertow_searched.so",
                  fs::copy_options::overwrite_existing);
    std::string var = decoy.string() + ":" + real.string();
    setenv("UNDERTOW_PLUGIN_PATH", var.c_str(), 1);
    undertow_plugin *p = nullptr;
    EXPECT_EQ(undertow_plugin_open("searched", &p), ENV_OK) << undertow_last_error(nullptr);
    if (p) {
        EXPECT_EQ(std::string(undertow_plugin_path(p)),
                  (real / "libundertow_searched.so").string());
    }
    undertow_plugin_close(p);

    std::string many;
    for (int i = 0; i < 100000; ++i) many += "/nonexistent/folder_" + std::to_string(i) + ":";
    setenv("UNDERTOW_PLUGIN_PATH", many.c_str(), 1);
    const std::string e = open_error("not_there");
    EXPECT_LT(e.size(), 2000u) << e.substr(0, 300); // 8 folders named, 99994 counted
    EXPECT_NE(e.find("and 99994 more"), std::string::npos) << e.substr(0, 600);
    unsetenv("UNDERTOW_PLUGIN_PATH");
}

// Issue 25, item 12: the first bad candidate of a name on the path stopped
// the search, where ld.so passes over a file that is not a library for it.
TEST(Loader, TheSearchPassesOverACandidateThatIsNotALibrary) {
    const fs::path bad = scratch("bad_candidate"), good = scratch("good_candidate");
    fs::create_directories(bad);
    fs::create_directories(good);
    std::ofstream(bad / "libundertow_skipped.so") << "not a library\n";
    fs::copy_file(UNDERTOW_PLUGIN_DIR "/libundertow_uniform.so", good / "libundertow_skipped.so",
                  fs::copy_options::overwrite_existing);
    const std::string var = bad.string() + ":" + good.string();
    setenv("UNDERTOW_PLUGIN_PATH", var.c_str(), 1);
    undertow_plugin *p = nullptr;
    EXPECT_EQ(undertow_plugin_open("skipped", &p), ENV_OK) << undertow_last_error(nullptr);
    if (p) {
        EXPECT_EQ(std::string(undertow_plugin_path(p)), (good / "libundertow_skipped.so").string());
    }
    undertow_plugin_close(p);
    // With no good candidate, every one is named with its reason.
    fs::remove(good / "libundertow_skipped.so");
    const std::string e = open_error("skipped");
    EXPECT_NE(e.find((bad / "libundertow_skipped.so").string() + ": not a shared library"),
              std::string::npos)
        << e;
    unsetenv("UNDERTOW_PLUGIN_PATH");
}

// The loader opens what it checked through /proc/self/fd/N; a descriptor
// number used again for another file must not hand back the first library.
TEST(Loader, EachFileOpenedIsItsOwnLibrary) {
    const char *plugins[] = {"uniform", "vortex", "uniform", "currents", "vortex"};
    const char *ids[] = {"undertow.uniform", "undertow.vortex", "undertow.uniform",
                         "undertow.currents", "undertow.vortex"};
    for (int i = 0; i < 5; ++i) {
        const std::string path =
            std::string(UNDERTOW_PLUGIN_DIR) + "/libundertow_" + plugins[i] + ".so";
        undertow_plugin *p = nullptr;
        ASSERT_EQ(undertow_plugin_open(path.c_str(), &p), ENV_OK) << undertow_last_error(nullptr);
        EXPECT_STREQ(undertow_plugin_get_info(p)->plugin_id, ids[i]);
        EXPECT_EQ(std::string(undertow_plugin_path(p)), path);
        undertow_plugin_close(p);
    }
}
