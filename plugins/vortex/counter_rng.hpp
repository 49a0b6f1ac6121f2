// Random numbers by address, not by sequence: the value for (seed, stream,
// a, b) is a pure function of those four, so any part of the field can be
// drawn in any order, from any thread, and come out the same.
#pragma once

#include <cmath>
#include <cstdint>

namespace undertow::rng {

// SplitMix64's finaliser: a bijective avalanche mix of 64 bits.
constexpr uint64_t mix(uint64_t z) {
    z += 0x9E3779B97F4A7C15ull;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

constexpr uint64_t hash(uint64_t seed, uint64_t stream, uint64_t a, uint64_t b = 0) {
    return mix(mix(mix(mix(seed) ^ stream) ^ a) ^ b);
}

// Uniform in [0, 1) with 53 random bits.
inline double uniform(uint64_t seed, uint64_t stream, uint64_t a, uint64_t b = 0) {
    return static_cast<double>(hash(seed, stream, a, b) >> 11) * 0x1.0p-53;
}

inline double uniform(uint64_t seed, uint64_t stream, uint64_t a, uint64_t b, double lo,
                      double hi) {
    return lo + (hi - lo) * uniform(seed, stream, a, b);
}

// Standard normal by Box-Muller on two addressed uniforms.
inline double normal(uint64_t seed, uint64_t stream, uint64_t a, uint64_t b = 0) {
    const uint64_t h = hash(seed, stream, a, b);
    const double u1 = (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53; // (0, 1)
    const double u2 = static_cast<double>(mix(h) >> 11) * 0x1.0p-53;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

// Named streams keep unrelated draws apart.
enum Stream : uint64_t {
    kSurfaceLayer = 1,
    kDepthOffset = 2,
    kTimeKnot = 3,
    kTimePhase = 4,
    kRandomWalk = 5,
    kNoiseMode = 6,
    kLayerCount = 7,
};

} // namespace undertow::rng
