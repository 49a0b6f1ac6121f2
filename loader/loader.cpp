// libundertow: finds, checks and opens plugin libraries, then forwards calls.
#include "undertow/loader.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/stat.h>

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <new>
#include <string>
#include <vector>

#include "elf_check.hpp"
#include "undertow/sdk/recent_messages.hpp"

struct undertow_plugin {
    std::atomic<int> refs{1};
    void *handle = nullptr;
    std::string path;
    env_plugin_info info{};
    env_get_info_TYPE get_info = nullptr;
    env_create_TYPE create = nullptr;
    env_destroy_TYPE destroy = nullptr;
    env_last_error_TYPE last_error = nullptr;
    env_current_eval_TYPE current_eval = nullptr;
    env_wave_eval_TYPE wave_eval = nullptr;
    env_current_gradient_TYPE current_gradient = nullptr; // interface >= 1.1
    env_wave_kinematics_TYPE wave_kinematics = nullptr;   // interface >= 1.2
    env_wave_transfer_TYPE wave_transfer = nullptr;
    env_wave_radiation_TYPE wave_radiation = nullptr;
    env_wave_impulse_response_TYPE wave_impulse_response = nullptr;
    env_wave_mean_load_TYPE wave_mean_load = nullptr; // interface >= 1.3
};

struct undertow_env {
    undertow_plugin *plugin;
    env_model *model;
    uint64_t id; // never reused, unlike the address, so no message outlives its env
};

namespace {

// The one error store: per thread, one message per env (id 0: the calls
// that have no env yet). Both the loader's own failures and the plugin's
// messages land here, so undertow_last_error never answers with a message
// older than the call that failed.
undertow::RecentMessages &error_store() {
    thread_local undertow::RecentMessages store;
    return store;
}
std::atomic<uint64_t> next_env_id{1};

env_status fail(uint64_t env_id, env_status status, const std::string &msg) {
    try {
        error_store().slot(env_id) = msg;
    } catch (...) {
    }
    return status;
}
env_status fail(const std::string &msg) { return fail(0, ENV_ERROR, msg); }
env_status fail(const undertow_env *env, const std::string &msg) {
    return fail(env ? env->id : 0, ENV_ERROR, msg);
}

// After a forwarded call: a status that is not OK keeps the plugin's message.
env_status keep_plugin_message(const undertow_env *env, env_status st) {
    if (st == ENV_OK) return st;
    const char *m = nullptr;
    try {
        m = env->plugin->last_error(env->model);
    } catch (...) {
    }
    return fail(env->id, st,
                m && *m ? m
                        : "the plugin gave status " + std::to_string(st) + " without a message");
}

void release(undertow_plugin *p) {
    if (p && p->refs.fetch_sub(1) == 1) {
        if (p->handle) dlclose(p->handle);
        delete p;
    }
}

std::string own_directory() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void *>(&undertow_plugin_open), &info) && info.dli_fname) {
        std::string f = info.dli_fname;
        size_t slash = f.rfind('/');
        if (slash != std::string::npos) return f.substr(0, slash);
    }
    return ".";
}

bool is_regular_file(const std::string &p) {
    struct stat st {};
    return stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// The file itself, by an absolute path without links: what is checked is
// what dlopen opens (a bare "x.so" would send dlopen through the library
// search path, to another file than the one checked in the working folder).
std::string absolute(const std::string &p) {
    char *r = realpath(p.c_str(), nullptr);
    if (!r) return p; // missing: the ELF check says so
    std::string s = r;
    std::free(r);
    return s;
}

bool looks_like_path(const std::string &s) {
    return s.find('/') != std::string::npos ||
           (s.size() > 3 && s.compare(s.size() - 3, 3, ".so") == 0);
}

bool valid_name(const std::string &s) {
    if (s.empty() || s.size() > 128) return false;
    for (char c : s)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
    return true;
}

// The folders a plugin name is looked for in: UNDERTOW_PLUGIN_PATH, then
// plugins/ beside this library (the build tree) and undertow/plugins/ (an
// install tree). Every file of the name, in that order.
std::vector<std::string> candidates(const std::string &name, std::string &tried) {
    std::vector<std::string> dirs;
    if (const char *env = std::getenv("UNDERTOW_PLUGIN_PATH")) {
        std::string s = env;
        size_t start = 0;
        while (start <= s.size()) {
            size_t colon = s.find(':', start);
            std::string d =
                s.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
            if (!d.empty()) dirs.push_back(d);
            if (colon == std::string::npos) break;
            start = colon + 1;
        }
    }
    std::string own = own_directory();
    dirs.push_back(own + "/plugins");
    dirs.push_back(own + "/undertow/plugins");
    // A folder (or anything but a file) of the plugin's name is passed over.
    constexpr size_t kNamed = 8; // folders named in the message; the rest counted
    std::vector<std::string> found;
    for (size_t i = 0; i < dirs.size(); ++i) {
        std::string candidate = dirs[i] + "/libundertow_" + name + ".so";
        if (i < kNamed) tried += (tried.empty() ? "" : ", ") + candidate;
        if (is_regular_file(candidate)) found.push_back(absolute(candidate));
    }
    if (dirs.size() > kNamed) tried += " and " + std::to_string(dirs.size() - kNamed) + " more";
    return found;
}

// Opens the file once, checks its ELF header on that descriptor and gives
// dlopen the same file through /proc/self/fd/N: a file swapped in under the
// name between the check and the load is never the one loaded. The
// descriptor of a loaded library stays open for the process's life (plugins
// are never unloaded, -z nodelete): ld.so knows the library by the name
// /proc/self/fd/N, and would hand it out again for another file that came to
// have the same number.
void *open_checked(const std::string &path, std::string &why) {
    static std::mutex mutex;
    static std::map<std::pair<dev_t, ino_t>, int> loaded; // file -> its kept descriptor
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) {
        why = std::string("cannot read file: ") + std::strerror(errno);
        return nullptr;
    }
    struct stat st {};
    if (fstat(fd, &st) != 0) {
        why = std::string("cannot read file: ") + std::strerror(errno);
        ::close(fd);
        return nullptr;
    }
    std::lock_guard lock(mutex);
    const auto known = loaded.find({st.st_dev, st.st_ino});
    const bool seen = known != loaded.end();
    const int use = seen ? known->second : fd;
    void *handle = nullptr;
    if (undertow::loader::check_elf_file(use, why)) {
        const std::string by_fd = "/proc/self/fd/" + std::to_string(use);
        handle = dlopen(by_fd.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            const char *e = dlerror();
            why = "dlopen failed: " + std::string(e ? e : "unknown error");
        }
    }
    if (handle && !seen) {
        loaded[{st.st_dev, st.st_ino}] = fd;
    } else {
        ::close(fd);
    }
    return handle;
}

template <class T> bool bind(void *handle, const char *symbol, T &out, std::string &missing) {
    dlerror();
    void *p = dlsym(handle, symbol);
    if (!p) {
        missing += (missing.empty() ? "" : ", ") + std::string(symbol);
        return false;
    }
    out = reinterpret_cast<T>(p);
    return true;
}

env_status open_plugin(const char *name_or_path, undertow_plugin **out) {
    if (!out) return fail("undertow_plugin_open: out is NULL");
    *out = nullptr;
    if (!name_or_path) return fail("undertow_plugin_open: name_or_path is NULL");
    std::string request = name_or_path;
    std::string path;
    void *handle = nullptr;
    if (looks_like_path(request)) {
        path = absolute(request);
        std::string why;
        handle = open_checked(path, why);
        if (!handle) return fail("undertow_plugin_open: " + path + ": " + why);
    } else {
        if (!valid_name(request))
            return fail("undertow_plugin_open: \"" + request +
                        "\" is neither a path nor a plugin name (letters, digits, '_' and '-')");
        std::string tried;
        const std::vector<std::string> found = candidates(request, tried);
        if (found.empty())
            return fail("undertow_plugin_open: no plugin named \"" + request + "\"; looked for " +
                        tried + " (set UNDERTOW_PLUGIN_PATH to add folders)");
        // As ld.so does, a candidate that is not a library for this process
        // is passed over for the next one of the name.
        std::string passed;
        for (const std::string &candidate : found) {
            std::string why;
            handle = open_checked(candidate, why);
            if (handle) {
                path = candidate;
                break;
            }
            passed += (passed.empty() ? "" : "; ") + candidate + ": " + why;
        }
        if (!handle)
            return fail("undertow_plugin_open: no usable plugin named \"" + request +
                        "\": " + passed);
    }
    auto *p = new undertow_plugin;
    p->handle = handle;
    p->path = path;
    std::string missing;
    bind(handle, "env_get_info", p->get_info, missing);
    bind(handle, "env_create", p->create, missing);
    bind(handle, "env_destroy", p->destroy, missing);
    bind(handle, "env_last_error", p->last_error, missing);
    bind(handle, "env_current_eval", p->current_eval, missing);
    bind(handle, "env_wave_eval", p->wave_eval, missing);
    if (!missing.empty()) {
        release(p);
        return fail("undertow_plugin_open: " + path + " is not an Undertow plugin: missing " +
                    missing);
    }

    env_loader_info loader{};
    loader.struct_size = sizeof(loader);
    loader.min_version = ENV_MAKE_VERSION(ENV_INTERFACE_VERSION_MAJOR, 0);
    loader.max_version = ENV_INTERFACE_VERSION;
    loader.host_name = "libundertow";
    env_plugin_info info{};
    info.struct_size = sizeof(info);
    env_status st = ENV_FATAL;
    try {
        st = p->get_info(&loader, &info);
    } catch (...) {
        release(p);
        return fail("undertow_plugin_open: " + path + ": env_get_info threw an exception");
    }
    if (st != ENV_OK) {
        const char *why_plugin = nullptr;
        try {
            why_plugin = p->last_error(nullptr);
        } catch (...) {
        }
        std::string msg = "undertow_plugin_open: " + path + " refused the handshake (status " +
                          std::to_string(st) + ")";
        if (why_plugin && *why_plugin) msg += ": " + std::string(why_plugin);
        release(p);
        return fail(msg);
    }
    if (info.version < loader.min_version || info.version > loader.max_version) {
        std::string msg = "undertow_plugin_open: " + path + " answered interface version " +
                          std::to_string(ENV_VERSION_MAJOR(info.version)) + "." +
                          std::to_string(ENV_VERSION_MINOR(info.version)) +
                          ", outside the offered range 1.0-" +
                          std::to_string(ENV_INTERFACE_VERSION_MAJOR) + "." +
                          std::to_string(ENV_INTERFACE_VERSION_MINOR);
        release(p);
        return fail(msg);
    }
    if (!info.plugin_id || !info.plugin_version) {
        release(p);
        return fail("undertow_plugin_open: " + path + " answered without an id or version");
    }
    if (ENV_VERSION_MINOR(info.version) >= 1) {
        std::string missing11;
        if (!bind(handle, "env_current_gradient", p->current_gradient, missing11)) {
            release(p);
            return fail("undertow_plugin_open: " + path +
                        " claims interface 1.1 but does not export env_current_gradient");
        }
    }
    if (ENV_VERSION_MINOR(info.version) >= 2) {
        std::string missing12;
        if (!bind(handle, "env_wave_kinematics", p->wave_kinematics, missing12) ||
            !bind(handle, "env_wave_transfer", p->wave_transfer, missing12) ||
            !bind(handle, "env_wave_radiation", p->wave_radiation, missing12) ||
            !bind(handle, "env_wave_impulse_response", p->wave_impulse_response, missing12)) {
            release(p);
            return fail("undertow_plugin_open: " + path +
                        " claims interface 1.2 but does not export " + missing12);
        }
    }
    if (ENV_VERSION_MINOR(info.version) >= 3) {
        std::string missing13;
        if (!bind(handle, "env_wave_mean_load", p->wave_mean_load, missing13)) {
            release(p);
            return fail("undertow_plugin_open: " + path +
                        " claims interface 1.3 but does not export " + missing13);
        }
    }
    p->info = info;
    *out = p;
    return ENV_OK;
}

} // namespace

extern "C" {

ENV_EXPORT env_status undertow_plugin_open(const char *name_or_path, undertow_plugin **out) {
    try {
        return open_plugin(name_or_path, out);
    } catch (const std::bad_alloc &) {
        return fail("undertow_plugin_open: out of memory");
    } catch (...) {
        return fail("undertow_plugin_open: unexpected exception");
    }
}

ENV_EXPORT const env_plugin_info *undertow_plugin_get_info(const undertow_plugin *plugin) {
    return plugin ? &plugin->info : nullptr;
}

ENV_EXPORT const char *undertow_plugin_path(const undertow_plugin *plugin) {
    return plugin ? plugin->path.c_str() : "";
}

ENV_EXPORT void undertow_plugin_close(undertow_plugin *plugin) { release(plugin); }

ENV_EXPORT env_status undertow_env_create(undertow_plugin *plugin, const char *config,
                                          const env_host_callbacks *host, undertow_env **out) {
    if (!out) return fail("undertow_env_create: out is NULL");
    *out = nullptr;
    if (!plugin) return fail("undertow_env_create: plugin is NULL");
    env_model *model = nullptr;
    env_status st = ENV_FATAL;
    try {
        st = plugin->create(config, host, &model);
    } catch (...) {
        return fail("undertow_env_create: " + plugin->path + ": env_create threw an exception");
    }
    if (st >= ENV_DISCARD || !model) {
        std::string why;
        try {
            const char *m = plugin->last_error(nullptr);
            why = m ? m : "";
        } catch (...) {
        }
        if (model) {
            try {
                plugin->destroy(model);
            } catch (...) {
            }
        }
        return fail(why.empty()
                        ? "undertow_env_create: env_create failed with status " + std::to_string(st)
                        : why);
    }
    try {
        auto *e = new undertow_env{plugin, model, next_env_id.fetch_add(1)};
        plugin->refs.fetch_add(1);
        *out = e;
    } catch (...) {
        plugin->destroy(model);
        return fail("undertow_env_create: out of memory");
    }
    return st;
}

ENV_EXPORT env_status undertow_env_open(const char *name_or_path, const char *config,
                                        const env_host_callbacks *host, undertow_env **out) {
    if (!out) return fail("undertow_env_open: out is NULL");
    *out = nullptr;
    undertow_plugin *plugin = nullptr;
    env_status st = undertow_plugin_open(name_or_path, &plugin);
    if (st != ENV_OK) return st;
    st = undertow_env_create(plugin, config, host, out);
    undertow_plugin_close(plugin);
    return st;
}

ENV_EXPORT void undertow_env_destroy(undertow_env *env) {
    if (!env) return;
    try {
        env->plugin->destroy(env->model);
    } catch (...) {
    }
    release(env->plugin);
    delete env;
}

ENV_EXPORT const undertow_plugin *undertow_env_plugin(const undertow_env *env) {
    return env ? env->plugin : nullptr;
}

ENV_EXPORT env_model *undertow_env_model(undertow_env *env) { return env ? env->model : nullptr; }

ENV_EXPORT env_status undertow_env_current_eval(undertow_env *env, double t, size_t n,
                                                const double *xyz, double *uvw) {
    if (!env) return fail("undertow_env_current_eval: env is NULL");
    try {
        return keep_plugin_message(env, env->plugin->current_eval(env->model, t, n, xyz, uvw));
    } catch (...) {
        return fail(env, "undertow_env_current_eval: the plugin threw an exception");
    }
}

ENV_EXPORT env_status undertow_env_current_gradient(undertow_env *env, double t, size_t n,
                                                    const double *xyz, double *grad) {
    if (!env) return fail("undertow_env_current_gradient: env is NULL");
    if (!env->plugin->current_gradient)
        return fail(env, "undertow_env_current_gradient: plugin serves interface 1.0, which has "
                         "no gradient");
    try {
        return keep_plugin_message(env, env->plugin->current_gradient(env->model, t, n, xyz, grad));
    } catch (...) {
        return fail(env, "undertow_env_current_gradient: the plugin threw an exception");
    }
}

// The 1.2 and 1.3 entry points: NULL env, or a plugin that serves an older
// interface, is an error with a message, never a call through NULL.
#define UNDERTOW_FORWARD_12(NAME, FIELD, ...)                                                      \
    if (!env) return fail(NAME ": env is NULL");                                                   \
    if (!env->plugin->FIELD)                                                                       \
        return fail(env, NAME ": the plugin serves interface 1." +                                 \
                             std::to_string(ENV_VERSION_MINOR(env->plugin->info.version)) +        \
                             ", which has no " #FIELD);                                            \
    try {                                                                                          \
        return keep_plugin_message(env, env->plugin->FIELD(env->model, __VA_ARGS__));              \
    } catch (...) {                                                                                \
        return fail(env, NAME ": the plugin threw an exception");                                  \
    }

ENV_EXPORT env_status undertow_env_wave_kinematics(undertow_env *env, double t, size_t n,
                                                   const double *xyz, double *vel, double *acc){
    UNDERTOW_FORWARD_12("undertow_env_wave_kinematics", wave_kinematics, t, n, xyz, vel, acc)}

ENV_EXPORT env_status
    undertow_env_wave_transfer(undertow_env *env, const env_wave_condition *condition, double *out){
        UNDERTOW_FORWARD_12("undertow_env_wave_transfer", wave_transfer, condition, out)}

ENV_EXPORT env_status
    undertow_env_wave_radiation(undertow_env *env, const env_wave_condition *condition,
                                double *added_mass, double *damping){
        UNDERTOW_FORWARD_12("undertow_env_wave_radiation", wave_radiation, condition, added_mass,
                            damping)}

ENV_EXPORT env_status
    undertow_env_wave_impulse_response(undertow_env *env, double submergence, double dt, size_t n,
                                       double *added_mass_inf, double *kernel){
        UNDERTOW_FORWARD_12("undertow_env_wave_impulse_response", wave_impulse_response,
                            submergence, dt, n, added_mass_inf, kernel)}

ENV_EXPORT env_status undertow_env_wave_mean_load(undertow_env *env,
                                                  const env_wave_condition *condition, double *out){
    UNDERTOW_FORWARD_12("undertow_env_wave_mean_load", wave_mean_load, condition, out)}

ENV_EXPORT env_status undertow_env_wave_eval(undertow_env *env, double t,
                                             const env_body_state *body, double wrench[6]) {
    if (!env) return fail("undertow_env_wave_eval: env is NULL");
    try {
        return keep_plugin_message(env, env->plugin->wave_eval(env->model, t, body, wrench));
    } catch (...) {
        return fail(env, "undertow_env_wave_eval: the plugin threw an exception");
    }
}

ENV_EXPORT const char *undertow_last_error(const undertow_env *env) {
    return error_store().find(env ? env->id : 0);
}

} // extern "C"
