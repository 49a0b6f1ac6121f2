#include "undertow/vortex/vortex_field.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "counter_rng.hpp"
#include "undertow/sdk/error.hpp"

namespace undertow::vortex {

namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr int kWalkLevels = 40; // random-walk tree spans 2^40 change periods either way

// Value after j steps of a unit-variance Gaussian random walk that starts at
// 0 for j = 0, drawn by random access: a Brownian bridge over [0, 2^40]
// refined at midpoints, each midpoint m having its own addressed normal.
// Any j costs 40 draws, and every j of one walk is consistent with the others.
double random_walk(uint64_t seed, uint64_t walk, int64_t j) {
    if (j == 0) return 0.0;
    const uint64_t key = 2 * walk + (j < 0 ? 1 : 0);
    const int64_t span = int64_t{1} << kWalkLevels;
    int64_t target = j < 0 ? -j : j;
    target = std::min(target, span);
    int64_t a = 0, b = span;
    double wa = 0.0;
    double wb = std::sqrt(static_cast<double>(span)) *
                rng::normal(seed, rng::kRandomWalk, key, static_cast<uint64_t>(span));
    while (true) {
        if (target == a) return wa;
        if (target == b) return wb;
        const int64_t m = a + (b - a) / 2;
        const double wm = 0.5 * (wa + wb) +
                          std::sqrt(static_cast<double>(b - a) / 4.0) *
                              rng::normal(seed, rng::kRandomWalk, key, static_cast<uint64_t>(m));
        if (target < m) {
            b = m;
            wb = wm;
        } else {
            a = m;
            wa = wm;
        }
    }
}

// Uniform cubic B-spline through knots xi_m in [-1, 1]: C2 in time, never
// outside [-1, 1], and with the knot grid shifted by a random phase per
// vortex so that no instant is special.
double bspline_process(uint64_t seed, uint64_t channel, double u) {
    const double m0 = std::floor(u);
    const double f = u - m0;
    const double f2 = f * f, f3 = f2 * f;
    const double w[4] = {(1.0 - f) * (1.0 - f) * (1.0 - f) / 6.0, (3.0 * f3 - 6.0 * f2 + 4.0) / 6.0,
                         (-3.0 * f3 + 3.0 * f2 + 3.0 * f + 1.0) / 6.0, f3 / 6.0};
    double s = 0.0;
    const int64_t base = static_cast<int64_t>(m0) - 1;
    for (int q = 0; q < 4; ++q) {
        const uint64_t knot = static_cast<uint64_t>(base + q);
        s += w[q] * (2.0 * rng::uniform(seed, rng::kTimeKnot, channel, knot) - 1.0);
    }
    return s;
}

} // namespace

double reflect_into(double x, double lo, double hi) {
    if (!(hi > lo)) return lo;
    const double L = hi - lo;
    double y = std::fmod(x - lo, 2.0 * L);
    if (y < 0.0) y += 2.0 * L;
    return lo + (y <= L ? y : 2.0 * L - y);
}

VortexField::VortexField(const VortexFieldParams &p) : p_(p) {
    const uint64_t seed = p_.seed;
    count_ = p_.vortices_min;
    if (p_.vortices_max > p_.vortices_min)
        count_ += static_cast<int>(std::floor(rng::uniform(seed, rng::kLayerCount, 0) *
                                              (p_.vortices_max - p_.vortices_min + 1)));
    const auto [xmin, xmax, ymin, ymax] = p_.domain_m;

    base_.assign(static_cast<size_t>(p_.layers), std::vector<Vortex>(static_cast<size_t>(count_)));
    for (int i = 0; i < count_; ++i) {
        const auto ii = static_cast<uint64_t>(i);
        Vortex &v = base_[0][static_cast<size_t>(i)];
        v.x = rng::uniform(seed, rng::kSurfaceLayer, ii, 0, xmin, xmax);
        v.y = rng::uniform(seed, rng::kSurfaceLayer, ii, 1, ymin, ymax);
        v.strength =
            rng::uniform(seed, rng::kSurfaceLayer, ii, 2, p_.circulation_min, p_.circulation_max);
        v.core =
            rng::uniform(seed, rng::kSurfaceLayer, ii, 3, p_.core_radius_min, p_.core_radius_max);
        v.sign = p_.sign == CirculationSign::Positive ||
                         rng::uniform(seed, rng::kSurfaceLayer, ii, 4) < 0.5
                     ? 1.0
                     : -1.0;
    }
    // Each layer is the one above plus a random offset whose spread per 100 m
    // is that of the depth band the step crosses.
    const double step_scale = std::sqrt(p_.layer_spacing_m / 100.0);
    for (int k = 1; k < p_.layers; ++k) {
        const double mid_depth = (k - 0.5) * p_.layer_spacing_m;
        const Variation &var =
            mid_depth < p_.depth.transition_depth_m ? p_.depth.shallow : p_.depth.deep;
        for (int i = 0; i < count_; ++i) {
            const uint64_t a = static_cast<uint64_t>(k) * 1000003u + static_cast<uint64_t>(i);
            const Vortex &up = base_[static_cast<size_t>(k - 1)][static_cast<size_t>(i)];
            Vortex &v = base_[static_cast<size_t>(k)][static_cast<size_t>(i)];
            v = up;
            v.x = reflect_into(up.x + step_scale * var.position_m *
                                          rng::normal(seed, rng::kDepthOffset, a, 0),
                               xmin, xmax);
            v.y = reflect_into(up.y + step_scale * var.position_m *
                                          rng::normal(seed, rng::kDepthOffset, a, 1),
                               ymin, ymax);
            v.strength = reflect_into(up.strength + step_scale * var.circulation *
                                                        rng::normal(seed, rng::kDepthOffset, a, 2),
                                      p_.circulation_min, p_.circulation_max);
            v.core = reflect_into(up.core + step_scale * var.core_radius_m *
                                                rng::normal(seed, rng::kDepthOffset, a, 3),
                                  p_.core_radius_min, p_.core_radius_max);
        }
    }
    knot_phase_.resize(static_cast<size_t>(count_));
    for (int i = 0; i < count_; ++i)
        knot_phase_[static_cast<size_t>(i)] =
            rng::uniform(seed, rng::kTimePhase, static_cast<uint64_t>(i));
    noise_ = ForecastNoiseField(p_.noise, seed);

    const size_t state_bytes = static_cast<size_t>(p_.layers) *
                               ((static_cast<size_t>(count_) + kLanes - 1) / kLanes * kLanes) * 4 *
                               sizeof(double);
    const size_t capacity =
        std::clamp<size_t>(size_t{512 * 1024} / std::max<size_t>(state_bytes, 1), 1, 4);
    cache_.resize(capacity);
}

VortexField::Perturbation VortexField::perturbation(int i, double t) const {
    const TimeEvolution &te = p_.time;
    const uint64_t base = 4 * static_cast<uint64_t>(i);
    Perturbation d{};
    if (te.mode == TimeMode::Smooth) {
        const double u = t / te.change_period_s + knot_phase_[static_cast<size_t>(i)];
        d.dx = te.smooth.position_m * bspline_process(p_.seed, base + 0, u);
        d.dy = te.smooth.position_m * bspline_process(p_.seed, base + 1, u);
        d.dstrength = te.smooth.circulation * bspline_process(p_.seed, base + 2, u);
        d.dcore = te.smooth.core_radius_m * bspline_process(p_.seed, base + 3, u);
    } else {
        const auto j = static_cast<int64_t>(std::floor(t / te.change_period_s));
        d.dx = te.step.position_m * random_walk(p_.seed, base + 0, j);
        d.dy = te.step.position_m * random_walk(p_.seed, base + 1, j);
        d.dstrength = te.step.circulation * random_walk(p_.seed, base + 2, j);
        d.dcore = te.step.core_radius_m * random_walk(p_.seed, base + 3, j);
    }
    return d;
}

// A vortex's perturbation is the same in every layer (it is drawn from the
// vortex's index and the time only): computed once per time, not once per
// layer, which at 20 layers of 10^5 vortices cost 2-25 s for each new time.
std::vector<VortexField::Perturbation> VortexField::perturbations(double t) const {
    std::vector<Perturbation> d(static_cast<size_t>(count_));
    for (int i = 0; i < count_; ++i) d[static_cast<size_t>(i)] = perturbation(i, t);
    return d;
}

std::vector<Vortex> VortexField::evolved(int layer, const std::vector<Perturbation> &d) const {
    std::vector<Vortex> out = base_[static_cast<size_t>(layer)];
    const auto [xmin, xmax, ymin, ymax] = p_.domain_m;
    for (size_t i = 0; i < out.size(); ++i) {
        Vortex &v = out[i];
        v.x = reflect_into(v.x + d[i].dx, xmin, xmax);
        v.y = reflect_into(v.y + d[i].dy, ymin, ymax);
        v.strength =
            reflect_into(v.strength + d[i].dstrength, p_.circulation_min, p_.circulation_max);
        v.core = reflect_into(v.core + d[i].dcore, p_.core_radius_min, p_.core_radius_max);
    }
    return out;
}

std::vector<Vortex> VortexField::vortices_at(int layer, double t) const {
    return evolved(layer, perturbations(t));
}

// Position along a Z-order curve over the domain (1024 cells a side).
uint64_t VortexField::morton_key(const Vortex &v) const {
    const auto [xmin, xmax, ymin, ymax] = p_.domain_m;
    auto cell = [](double a, double lo, double hi) {
        const double f = std::clamp((a - lo) / (hi - lo), 0.0, 1.0);
        return static_cast<uint64_t>(std::min(1023.0, std::floor(f * 1024.0)));
    };
    const uint64_t ix = cell(v.x, xmin, xmax), iy = cell(v.y, ymin, ymax);
    uint64_t key = 0;
    for (int b = 0; b < 10; ++b)
        key |= ((ix >> b) & 1u) << (2 * b) | ((iy >> b) & 1u) << (2 * b + 1);
    return key;
}

std::shared_ptr<const FieldState> VortexField::build_state(double t) const {
    auto state = std::make_shared<FieldState>();
    state->layers.resize(static_cast<size_t>(p_.layers));
    const double to_c = p_.velocity_scale / kTwoPi;
    const std::vector<Perturbation> d = perturbations(t);
    for (int k = 0; k < p_.layers; ++k) {
        std::vector<Vortex> vs = evolved(k, d);
        // Z-order for cache locality: the key of each vortex computed once
        // (in the comparator it was computed 2 log n times per vortex, most of
        // a new time's cost), ties kept in index order as a stable sort would.
        std::vector<std::pair<uint64_t, uint32_t>> order(vs.size());
        for (size_t i = 0; i < vs.size(); ++i)
            order[i] = {morton_key(vs[i]), static_cast<uint32_t>(i)};
        std::sort(order.begin(), order.end());
        std::vector<Vortex> sorted(vs.size());
        for (size_t i = 0; i < vs.size(); ++i) sorted[i] = vs[order[i].second];
        vs = std::move(sorted);
        LayerSoA &L = state->layers[static_cast<size_t>(k)];
        L.resize_padded(vs.size());
        for (size_t i = 0; i < vs.size(); ++i) {
            L.x0[i] = vs[i].x;
            L.y0[i] = vs[i].y;
            L.c[i] = vs[i].sign * vs[i].strength * to_c;
            L.inv_d2[i] = 1.0 / (vs[i].core * vs[i].core);
        }
    }
    return state;
}

uint64_t VortexField::cache_key(double t) const {
    if (p_.time.mode == TimeMode::Step)
        return static_cast<uint64_t>(static_cast<int64_t>(std::floor(t / p_.time.change_period_s)));
    return std::bit_cast<uint64_t>(t);
}

// Per-time state is shared by every thread through a small LRU cache; two
// threads that miss at once both build the same deterministic state.
std::shared_ptr<const FieldState> VortexField::state_at(double t) const {
    // Knot and period indices are 64-bit integers; beyond this the field is
    // not defined (found by fuzz_eval: t = 1e300 overflowed the conversion).
    if (!(std::fabs(t) <= kMaxAbsTime_s))
        throw Error(ENV_ERROR, "time t = " + std::to_string(t) +
                                   " s is outside the vortex field's range of +-1e15 s");
    const uint64_t key = cache_key(t);
    {
        std::lock_guard<std::mutex> lock(cache_mutex_);
        for (CacheEntry &e : cache_)
            if (e.state && e.key == key) {
                e.stamp = ++clock_;
                return e.state;
            }
    }
    std::shared_ptr<const FieldState> fresh = build_state(t);
    std::lock_guard<std::mutex> lock(cache_mutex_);
    CacheEntry *victim = &cache_[0];
    for (CacheEntry &e : cache_) {
        if (e.state && e.key == key) return e.state;
        if (!e.state || e.stamp < victim->stamp) victim = &e;
    }
    victim->key = key;
    victim->stamp = ++clock_;
    victim->state = fresh;
    return fresh;
}

// The upper layer of the pair that brackets depth -z, and the blend weight
// of the lower one. Above the surface the surface layer holds, below the
// deepest layer the deepest.
std::pair<int, double> VortexField::layer_pair(double z) const {
    const int last = p_.layers - 1;
    const double fk = -z / p_.layer_spacing_m;
    if (!(fk < static_cast<double>(last))) return {last, 0.0};
    const int k = static_cast<int>(fk);
    double w = fk - k;
    if (p_.blend == Blend::Smooth) w = w * w * (3.0 - 2.0 * w);
    return {k, w};
}

void VortexField::velocity(double t, std::span<const double> xyz, std::span<double> uvw) const {
    const std::shared_ptr<const FieldState> state = state_at(t);
    const size_t n = xyz.size() / 3;
    for (size_t q = 0; q < n; ++q) {
        const double x = xyz[3 * q], y = xyz[3 * q + 1];
        const auto [k, w] = layer_pair(std::min(xyz[3 * q + 2], 0.0));
        double u = 0.0, v = 0.0;
        layer_velocity(state->layers[static_cast<size_t>(k)], x, y, u, v);
        if (w > 0.0) {
            double u2 = 0.0, v2 = 0.0;
            layer_velocity(state->layers[static_cast<size_t>(k + 1)], x, y, u2, v2);
            u = (1.0 - w) * u + w * u2;
            v = (1.0 - w) * v + w * v2;
        }
        uvw[3 * q] = u;
        uvw[3 * q + 1] = v;
        uvw[3 * q + 2] = 0.0;
    }
    const double rel_sigma = noise_.relative_sigma(t);
    if (!(rel_sigma > 0.0)) return;
    // The noise in chunks: its kernel takes eight points at a time.
    constexpr size_t kChunk = 64;
    double xi[2 * kChunk];
    for (size_t q0 = 0; q0 < n; q0 += kChunk) {
        const size_t m = std::min(kChunk, n - q0);
        noise_.sample(t, xyz.subspan(3 * q0, 3 * m), std::span<double>(xi, 2 * m));
        for (size_t j = 0; j < m; ++j) {
            double *out = &uvw[3 * (q0 + j)];
            const double sigma = rel_sigma * std::sqrt(std::fma(out[0], out[0], out[1] * out[1]));
            out[0] += sigma * xi[2 * j];
            out[1] += sigma * xi[2 * j + 1];
        }
    }
}

void VortexField::gradient(double t, std::span<const double> xyz, std::span<double> grad) const {
    const std::shared_ptr<const FieldState> state = state_at(t);
    const size_t n = xyz.size() / 3;
    const double rel_sigma = noise_.relative_sigma(t);
    constexpr size_t kChunk = 64;
    double speed_grad[3 * kChunk], xi[2 * kChunk], dxi[4 * kChunk];
    for (size_t q0 = 0; q0 < n; q0 += kChunk) {
        const size_t chunk = std::min(kChunk, n - q0);
        for (size_t j = 0; j < chunk; ++j) {
            const size_t q = q0 + j;
            const double x = xyz[3 * q], y = xyz[3 * q + 1];
            const auto [k, w] = layer_pair(std::min(xyz[3 * q + 2], 0.0));
            double u = 0.0, v = 0.0, g[4];
            layer_velocity_gradient(state->layers[static_cast<size_t>(k)], x, y, u, v, g);
            if (w > 0.0) {
                double u2 = 0.0, v2 = 0.0, g2[4];
                layer_velocity_gradient(state->layers[static_cast<size_t>(k + 1)], x, y, u2, v2,
                                        g2);
                u = (1.0 - w) * u + w * u2;
                v = (1.0 - w) * v + w * v2;
                for (int c = 0; c < 4; ++c) g[c] = (1.0 - w) * g[c] + w * g2[c];
            }
            for (int c = 0; c < 4; ++c) grad[4 * q + static_cast<size_t>(c)] = g[c];
            // |V| and its x and y derivatives, for the noise's sigma.
            const double speed = std::sqrt(std::fma(u, u, v * v));
            speed_grad[3 * j] = speed;
            speed_grad[3 * j + 1] = speed > 0.0 ? (u * g[0] + v * g[2]) / speed : 0.0;
            speed_grad[3 * j + 2] = speed > 0.0 ? (u * g[1] + v * g[3]) / speed : 0.0;
        }
        if (!(rel_sigma > 0.0)) continue;
        // d(sigma xi)/dx = rel_sigma (d|V|/dx xi + |V| dxi/dx).
        noise_.sample(t, xyz.subspan(3 * q0, 3 * chunk), std::span<double>(xi, 2 * chunk),
                      std::span<double>(dxi, 4 * chunk));
        for (size_t j = 0; j < chunk; ++j) {
            double *g = &grad[4 * (q0 + j)];
            const double speed = speed_grad[3 * j], dsdx = speed_grad[3 * j + 1],
                         dsdy = speed_grad[3 * j + 2];
            const double *e = &xi[2 * j], *de = &dxi[4 * j];
            g[0] += rel_sigma * (dsdx * e[0] + speed * de[0]);
            g[1] += rel_sigma * (dsdy * e[0] + speed * de[1]);
            g[2] += rel_sigma * (dsdx * e[1] + speed * de[2]);
            g[3] += rel_sigma * (dsdy * e[1] + speed * de[3]);
        }
    }
}

size_t VortexField::footprint_bytes() const {
    const size_t padded = (static_cast<size_t>(count_) + kLanes - 1) / kLanes * kLanes;
    const size_t state = static_cast<size_t>(p_.layers) * padded * 4 * sizeof(double) +
                         static_cast<size_t>(p_.layers) * sizeof(LayerSoA);
    return sizeof(*this) + base_.size() * static_cast<size_t>(count_) * sizeof(Vortex) +
           knot_phase_.size() * sizeof(double) + cache_.size() * (state + sizeof(CacheEntry)) +
           2 * static_cast<size_t>(p_.noise.modes) * 5 * sizeof(double);
}

} // namespace undertow::vortex
