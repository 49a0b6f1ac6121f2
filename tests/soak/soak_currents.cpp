// Soak: many current evaluations through the loader, with the resident set
// size sampled along the way, to show that memory stays flat. Not in CI.
// Usage: soak_currents PLUGIN CONFIG_JSON TOTAL_POINTS [BATCH]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "resident_set.hpp"
#include "undertow/loader.h"

int main(int argc, char **argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: %s PLUGIN CONFIG_JSON TOTAL_POINTS [BATCH]\n", argv[0]);
        return 2;
    }
    const double total = std::atof(argv[3]);
    const size_t batch = argc > 4 ? static_cast<size_t>(std::atol(argv[4])) : 1000;
    undertow_env *env = nullptr;
    if (undertow_env_open(argv[1], argv[2], nullptr, &env) != ENV_OK) {
        std::fprintf(stderr, "%s\n", undertow_last_error(nullptr));
        return 1;
    }
    std::vector<double> xyz(3 * batch), uvw(3 * batch);
    for (size_t i = 0; i < batch; ++i) {
        xyz[3 * i] = -900.0 + 1.7 * static_cast<double>(i);
        xyz[3 * i + 1] = 600.0 - 1.1 * static_cast<double>(i);
        xyz[3 * i + 2] = -0.09 * static_cast<double>(i % 1000);
    }
    const auto start = std::chrono::steady_clock::now();
    double done = 0, next_report = 0;
    long first_rss = -1, max_rss = 0;
    size_t call = 0;
    while (done < total) {
        // A new time every call: the per-time caches turn over all the time.
        const double t = 0.5 * static_cast<double>(call++);
        if (undertow_env_current_eval(env, t, batch, xyz.data(), uvw.data()) >= ENV_ERROR) {
            std::fprintf(stderr, "%s\n", undertow_last_error(env));
            return 1;
        }
        done += static_cast<double>(batch);
        if (done >= next_report) {
            const long rss = rss_kib();
            if (first_rss < 0) first_rss = rss;
            max_rss = std::max(max_rss, rss);
            const double s =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::printf("%12.0f points  %7.1f s  RSS %ld KiB\n", done, s, rss);
            std::fflush(stdout);
            next_report += total / 10;
        }
    }
    std::printf("RSS first %ld KiB, max %ld KiB after %.0f points in %zu calls\n", first_rss,
                max_rss, done, call);
    undertow_env_destroy(env);
    return 0;
}
