#include "undertow/currents/gridded_current.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "undertow/sdk/error.hpp"

namespace undertow::currents {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Bracket {
    size_t i0 = 0, i1 = 0;
    double w = 0.0; // weight of i1
    bool inside = true;
};

// Where x falls on an ascending axis. A single node holds everywhere. On a
// nearly uniform axis (inv_step > 0; float coordinates are never exactly
// uniform) the cell is guessed by arithmetic, then corrected against the
// nodes, so the answer is the same as the binary search's.
Bracket locate(const std::vector<double> &a, double x, bool clamp, double inv_step = 0.0) {
    Bracket b;
    const size_t n = a.size();
    if (n <= 1) return b;
    // A node converted from degrees to metres and back lands within rounding
    // of where it was (a grid written by the Python package's field() lost
    // its edge nodes): within 1e-9 of the axis span is on the edge.
    const double slack = 1e-9 * (a.back() - a.front());
    if (x < a.front() && x >= a.front() - slack) x = a.front();
    if (x > a.back() && x <= a.back() + slack) x = a.back();
    if (x < a.front() || x > a.back()) {
        if (!clamp) {
            b.inside = false;
            return b;
        }
        x = std::clamp(x, a.front(), a.back());
    }
    size_t i;
    if (inv_step > 0.0) {
        i = static_cast<size_t>(
            std::min(static_cast<double>(n - 2), std::floor((x - a.front()) * inv_step)));
        while (i > 0 && a[i] > x) --i;
        while (i + 2 < n && a[i + 1] <= x) ++i;
    } else {
        i = static_cast<size_t>(std::upper_bound(a.begin(), a.end(), x) - a.begin());
        i = i == 0 ? 0 : i - 1;
        if (i >= n - 1) i = n - 2;
    }
    b.i0 = i;
    b.i1 = i + 1;
    b.w = (x - a[i]) / (a[i + 1] - a[i]);
    return b;
}

double uniform_inverse_step(const std::vector<double> &a) {
    if (a.size() < 3) return 0.0;
    const double step = (a.back() - a.front()) / static_cast<double>(a.size() - 1);
    for (size_t i = 1; i < a.size(); ++i)
        if (std::fabs((a[i] - a[i - 1]) - step) > 0.01 * step) return 0.0; // the guess is corrected
    return 1.0 / step;
}

struct Corners {
    size_t index[8];
    double weight[8];
    int count = 0;
};

// Interpolates one component from a slice; false when a corner that counts
// is masked (and, with nearest, none is left).
bool interpolate(const std::vector<float> &f, const Corners &c, bool nearest, double &out) {
    double sum = 0.0;
    bool masked = false;
    for (int k = 0; k < c.count; ++k) {
        if (c.weight[k] == 0.0) continue;
        const float v = f[c.index[k]];
        if (std::isnan(v)) {
            masked = true;
            continue;
        }
        sum += c.weight[k] * static_cast<double>(v);
    }
    if (!masked) {
        out = sum;
        return true;
    }
    if (!nearest) return false;
    int best = -1;
    for (int k = 0; k < c.count; ++k)
        if (!std::isnan(f[c.index[k]]) && (best < 0 || c.weight[k] > c.weight[best])) best = k;
    if (best < 0) return false;
    out = f[c.index[best]];
    return true;
}

// All components of one slice at once; the common case (no masked corner)
// reads each corner once.
bool interpolate_slice(const GridSlice &s, const Corners &c, bool nearest, double out[3]) {
    double u = 0.0, v = 0.0;
    bool masked = false;
    for (int k = 0; k < c.count; ++k) {
        const float fu = s.u[c.index[k]], fv = s.v[c.index[k]];
        masked |= std::isnan(fu) | std::isnan(fv);
        u += c.weight[k] * static_cast<double>(fu);
        v += c.weight[k] * static_cast<double>(fv);
    }
    double w = 0.0;
    if (!masked && !s.w.empty())
        for (int k = 0; k < c.count; ++k) w += c.weight[k] * static_cast<double>(s.w[c.index[k]]);
    if (!masked && !std::isnan(w)) {
        out[0] = u, out[1] = v, out[2] = w;
        return true;
    }
    // A masked corner of zero weight does not count.
    out[2] = 0.0;
    return interpolate(s.u, c, nearest, out[0]) && interpolate(s.v, c, nearest, out[1]) &&
           (s.w.empty() || interpolate(s.w, c, nearest, out[2]));
}

} // namespace

GriddedCurrent::GriddedCurrent(std::unique_ptr<GridReader> reader, GridOptions options,
                               std::unique_ptr<CurrentSource> fallback)
    : reader_(std::move(reader)), opt_(options), fallback_(std::move(fallback)) {
    const GridAxes &a = reader_->axes();
    nx_ = a.x_m.size();
    ny_ = a.y_m.size();
    nz_ = std::max<size_t>(1, a.depth_m.size());
    inv_dx_ = uniform_inverse_step(a.x_m);
    inv_dy_ = uniform_inverse_step(a.y_m);
    if (nx_ == 0 || ny_ == 0 || a.time_s.empty())
        throw Error(ENV_ERROR, reader_->describe() + ": the grid has an empty axis");
    opt_.cache_slices =
        std::max<size_t>(opt_.cache_slices, opt_.time == TimeInterpolation::Cubic ? 4 : 2);
    cache_.reserve(opt_.cache_slices);
    if ((opt_.outside == OutsidePolicy::Fallback || opt_.outside_time == OutsidePolicy::Fallback ||
         opt_.masked == MaskedPolicy::Fallback) &&
        !fallback_)
        throw Error(ENV_ERROR, "a fallback policy needs a 'fallback' source");
}

std::string GriddedCurrent::describe() const { return reader_->describe(); }

size_t GriddedCurrent::slices_read() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return misses_;
}

size_t GriddedCurrent::cache_bytes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    size_t b = 0;
    for (const Entry &e : cache_)
        if (e.slice)
            b += (e.slice->u.size() + e.slice->v.size() + e.slice->w.size()) * sizeof(float);
    return b;
}

std::shared_ptr<const GridSlice> GriddedCurrent::slice(size_t index) const {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        for (Entry &e : cache_)
            if (e.index == index && e.slice) {
                e.stamp = ++clock_;
                return e.slice;
            }
    }
    auto fresh = std::make_shared<const GridSlice>(reader_->read_slice(index));
    std::lock_guard<std::mutex> lock(mutex_);
    for (Entry &e : cache_)
        if (e.index == index && e.slice) return e.slice;
    ++misses_;
    if (cache_.size() < opt_.cache_slices) {
        cache_.push_back({index, ++clock_, fresh});
    } else {
        Entry *victim = &cache_[0];
        for (Entry &e : cache_)
            if (e.stamp < victim->stamp) victim = &e;
        *victim = {index, ++clock_, fresh};
    }
    return fresh;
}

void GriddedCurrent::eval(double t, std::span<const double> xyz, std::span<double> uvw,
                          std::span<uint8_t> valid) const {
    const GridAxes &a = reader_->axes();
    const size_t n = xyz.size() / 3;
    std::fill(valid.begin(), valid.end(), uint8_t{1});

    // Time: which slices, with which weights.
    const size_t nt = a.time_s.size();
    bool time_ok = true;
    double tt = t;
    if (nt > 1 && (t < a.time_s.front() || t > a.time_s.back())) {
        if (opt_.outside_time == OutsidePolicy::Clamp)
            tt = std::clamp(t, a.time_s.front(), a.time_s.back());
        else
            time_ok = false;
    }
    size_t ids[4] = {0, 0, 0, 0};
    double tw[4] = {1.0, 0.0, 0.0, 0.0};
    int nslices = 1;
    if (time_ok && nt > 1) {
        const Bracket b = locate(a.time_s, tt, true);
        if (opt_.time == TimeInterpolation::Cubic) {
            // Catmull-Rom on the four nearest slices (ends repeated).
            const double s = b.w, s2 = s * s, s3 = s2 * s;
            const size_t im = b.i0 == 0 ? 0 : b.i0 - 1, ip = std::min(nt - 1, b.i1 + 1);
            ids[0] = im, ids[1] = b.i0, ids[2] = b.i1, ids[3] = ip;
            tw[0] = 0.5 * (-s3 + 2 * s2 - s);
            tw[1] = 0.5 * (3 * s3 - 5 * s2 + 2);
            tw[2] = 0.5 * (-3 * s3 + 4 * s2 + s);
            tw[3] = 0.5 * (s3 - s2);
            nslices = 4;
        } else {
            ids[0] = b.i0, ids[1] = b.i1;
            tw[0] = 1.0 - b.w, tw[1] = b.w;
            nslices = 2;
        }
    }
    std::shared_ptr<const GridSlice> sl[4];
    if (time_ok)
        for (int k = 0; k < nslices; ++k) sl[k] = slice(ids[k]);

    const bool clamp = opt_.outside == OutsidePolicy::Clamp;
    const bool nearest = opt_.masked == MaskedPolicy::Nearest;
    std::vector<size_t> need_fallback;
    for (size_t q = 0; q < n; ++q) {
        double *out = &uvw[3 * q];
        out[0] = out[1] = out[2] = kNaN;
        bool ok = time_ok;
        bool outside = !time_ok;
        Corners c;
        if (ok) {
            const Bracket bx = locate(a.x_m, xyz[3 * q], clamp, inv_dx_);
            const Bracket by = locate(a.y_m, xyz[3 * q + 1], clamp, inv_dy_);
            const double depth = std::max(0.0, -xyz[3 * q + 2]);
            const Bracket bz = a.depth_m.size() > 1 ? locate(a.depth_m, depth, clamp) : Bracket{};
            if (!bx.inside || !by.inside || !bz.inside) {
                ok = false;
                outside = true;
            } else {
                const size_t zs[2] = {bz.i0, bz.i1}, ys[2] = {by.i0, by.i1}, xs[2] = {bx.i0, bx.i1};
                const double wz[2] = {1 - bz.w, bz.w}, wy[2] = {1 - by.w, by.w},
                             wx[2] = {1 - bx.w, bx.w};
                const int nzc = a.depth_m.size() > 1 ? 2 : 1; // a 2-D grid has 4 corners
                for (int iz = 0; iz < nzc; ++iz)
                    for (int iy = 0; iy < 2; ++iy)
                        for (int ix = 0; ix < 2; ++ix) {
                            c.index[c.count] = (zs[iz] * ny_ + ys[iy]) * nx_ + xs[ix];
                            c.weight[c.count] = wz[iz] * wy[iy] * wx[ix];
                            ++c.count;
                        }
            }
        }
        if (ok) {
            double u = 0, v = 0, w = 0;
            for (int k = 0; k < nslices && ok; ++k) {
                if (tw[k] == 0.0) continue;
                double cv3[3];
                ok = interpolate_slice(*sl[k], c, nearest, cv3);
                u += tw[k] * cv3[0];
                v += tw[k] * cv3[1];
                w += tw[k] * cv3[2];
            }
            if (ok) {
                out[0] = u;
                out[1] = v;
                out[2] = w;
            }
        }
        if (!ok) {
            const bool to_fallback =
                outside ? (time_ok ? opt_.outside : opt_.outside_time) == OutsidePolicy::Fallback
                        : opt_.masked == MaskedPolicy::Fallback;
            if (to_fallback)
                need_fallback.push_back(q);
            else
                valid[q] = 0;
        }
    }
    if (!need_fallback.empty()) {
        std::vector<double> fx, fu(3 * need_fallback.size());
        std::vector<uint8_t> fv(need_fallback.size());
        for (size_t q : need_fallback) fx.insert(fx.end(), &xyz[3 * q], &xyz[3 * q] + 3);
        fallback_->eval(t, fx, fu, fv);
        for (size_t j = 0; j < need_fallback.size(); ++j) {
            const size_t q = need_fallback[j];
            for (int k = 0; k < 3; ++k)
                uvw[3 * q + static_cast<size_t>(k)] = fu[3 * j + static_cast<size_t>(k)];
            valid[q] = fv[j];
        }
    }
}

} // namespace undertow::currents
