// Soak: wave evaluations through the loader (wrench, and every 100th call
// the transfer functions at a new frequency, which fills and turns over the
// section-damping cache), with the resident set size sampled along the way.
// Not in CI. Usage: soak_waves CONFIG_JSON TOTAL_CALLS
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "resident_set.hpp"
#include "undertow/loader.h"

int main(int argc, char **argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s CONFIG_JSON TOTAL_CALLS\n", argv[0]);
        return 2;
    }
    const long total = std::atol(argv[2]);
    undertow_env *env = nullptr;
    if (undertow_env_open("waves", argv[1], nullptr, &env) != ENV_OK) {
        std::fprintf(stderr, "%s\n", undertow_last_error(nullptr));
        return 1;
    }
    env_body_state b{};
    b.struct_size = sizeof b;
    b.orientation[0] = 1;
    b.linear_velocity[0] = 1.5;
    const auto start = std::chrono::steady_clock::now();
    long first_rss = -1, max_rss = 0;
    double w[6], tf[48], sum = 0;
    for (long i = 0; i < total; ++i) {
        const double t = 0.01 * static_cast<double>(i);
        b.position[0] = 1.5 * t;
        b.position[2] = -2.5 - 0.5 * std::sin(0.1 * t);
        if (undertow_env_wave_eval(env, t, &b, w) >= ENV_ERROR) {
            std::fprintf(stderr, "%s\n", undertow_last_error(env));
            return 1;
        }
        sum += w[2];
        if (i % 100 == 0) {
            env_wave_condition c{sizeof(env_wave_condition),
                                 0,
                                 0.3 + 1e-5 * static_cast<double>(i % 400000),
                                 2.0,
                                 1.5,
                                 2.5};
            undertow_env_wave_transfer(env, &c, tf);
        }
        if (i % (total / 10) == 0 || i + 1 == total) {
            const long rss = rss_kib();
            if (first_rss < 0) first_rss = rss;
            max_rss = std::max(max_rss, rss);
            const double s =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            std::printf("%10ld calls  %7.1f s  RSS %ld KiB\n", i + 1, s, rss);
            std::fflush(stdout);
        }
    }
    std::printf("RSS first %ld KiB, max %ld KiB after %ld wave evaluations (checksum %.6g)\n",
                first_rss, max_rss, total, sum);
    undertow_env_destroy(env);
    return 0;
}
