#include "radiation_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Eigenvalues>

namespace undertow::radiation {

double Term::g(double t) const {
    const double e = std::exp(-a * t);
    if (w == 0) return e;
    return e * (std::cos(w * t) + sign * (a / w) * std::sin(w * t));
}

std::complex<double> Term::transform(double omega) const {
    // e^{(-a + iw)t} transforms to 1 / (a + i(omega - w)); cos and sin are
    // its halves with the conjugate pole's.
    const std::complex<double> low = 1.0 / std::complex<double>(a, omega - w);
    if (w == 0) return low;
    const std::complex<double> high = 1.0 / std::complex<double>(a, omega + w);
    const std::complex<double> cosine = 0.5 * (low + high),
                               sine = (low - high) / std::complex<double>(0, 2);
    return cosine + (sign * a / w) * sine;
}

Matrix6d Fit::kernel(double t) const {
    Matrix6d k = Matrix6d::Zero();
    for (const Term &term : terms) k += term.g(t) * term.P;
    return k;
}

namespace {

Matrix6d project_psd(const Matrix6d &m) {
    const Eigen::SelfAdjointEigenSolver<Matrix6d> es(0.5 * (m + m.transpose()));
    const Eigen::Matrix<double, 6, 1> d = es.eigenvalues().cwiseMax(0.0);
    return es.eigenvectors() * d.asDiagonal() * es.eigenvectors().transpose();
}

// Candidate filters at one resolution `step`: real poles on a geometric grid
// from 1/T to w_max, and oscillations whose half-width is the grid's spacing
// (damping ratio `step`), spaced by step * knee below the knee and by a
// factor 1 + step above it, each with both signs of its sine part. The
// narrower the filters, the faster their transfer functions die away from
// their peaks, and the closer the sum follows the steep flanks of a body's
// B(w); halving the step halves the fit's error.
std::vector<Term> dictionary(double T, double wmax, double step) {
    std::vector<Term> d;
    constexpr int n_real = 12;
    for (int m = 0; m < n_real; ++m) {
        Term t;
        t.a = (1.0 / T) * std::pow(wmax * T, static_cast<double>(m) / (n_real - 1));
        d.push_back(t);
    }
    auto add = [&](double w) {
        for (int sign : {1, -1}) {
            Term t;
            t.w = w;
            t.a = step * w / std::sqrt(1 - step * step);
            t.sign = sign;
            d.push_back(t);
        }
    };
    const double knee = 0.2 * wmax;
    const int below = static_cast<int>(std::lround(1 / step));
    for (int j = 1; j < below; ++j) add(knee * step * j);
    for (int j = 0;; ++j) {
        const double w = knee * std::pow(1 + step, j);
        if (w > wmax) break;
        add(w);
    }
    return d;
}

// Lawson and Hanson's non-negative least squares, min |A x - b| with x >= 0,
// on the normal equations: G = A^T A (unit diagonal: columns of unit norm)
// and c = A^T b, so that each step solves only the passive set's small system.
Eigen::VectorXd nnls(const Eigen::MatrixXd &G, const Eigen::VectorXd &c) {
    const Eigen::Index n = G.cols();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    std::vector<bool> passive(static_cast<size_t>(n), false);
    const double tol = 1e-12 * c.cwiseAbs().maxCoeff();
    for (int outer = 0; outer < 3 * n; ++outer) {
        const Eigen::VectorXd w = c - G * x;
        Eigen::Index best = -1;
        double top = tol;
        for (Eigen::Index i = 0; i < n; ++i)
            if (!passive[static_cast<size_t>(i)] && w[i] > top) top = w[i], best = i;
        if (best < 0) break;
        passive[static_cast<size_t>(best)] = true;
        for (int inner = 0; inner < 3 * n; ++inner) {
            std::vector<Eigen::Index> idx;
            for (Eigen::Index i = 0; i < n; ++i)
                if (passive[static_cast<size_t>(i)]) idx.push_back(i);
            const auto k = static_cast<Eigen::Index>(idx.size());
            Eigen::MatrixXd Gs(k, k);
            Eigen::VectorXd cs(k);
            for (Eigen::Index r = 0; r < k; ++r) {
                cs[r] = c[idx[static_cast<size_t>(r)]];
                for (Eigen::Index q = 0; q < k; ++q)
                    Gs(r, q) = G(idx[static_cast<size_t>(r)], idx[static_cast<size_t>(q)]);
            }
            const Eigen::VectorXd z = Gs.ldlt().solve(cs);
            if (z.minCoeff() > 0) {
                x.setZero();
                for (size_t q = 0; q < idx.size(); ++q) x[idx[q]] = z[static_cast<Eigen::Index>(q)];
                break;
            }
            double alpha = 1;
            for (size_t q = 0; q < idx.size(); ++q)
                if (z[static_cast<Eigen::Index>(q)] <= 0)
                    alpha =
                        std::min(alpha, x[idx[q]] / (x[idx[q]] - z[static_cast<Eigen::Index>(q)]));
            for (size_t q = 0; q < idx.size(); ++q)
                x[idx[q]] += alpha * (z[static_cast<Eigen::Index>(q)] - x[idx[q]]);
            for (size_t q = 0; q < idx.size(); ++q)
                if (x[idx[q]] <= 1e-15 * x.cwiseAbs().maxCoeff()) {
                    x[idx[q]] = 0;
                    passive[static_cast<size_t>(idx[q])] = false;
                }
        }
    }
    return x;
}

using Rows = Eigen::Matrix<double, Eigen::Dynamic, 36, Eigen::RowMajor>; // a 6 x 6 per row

// A weighted least-squares problem in the filters' matrices: rows are the
// samples (already multiplied by the square root of their weight), one column
// per candidate filter, and the targets' 36 entries per row.
struct Design {
    Eigen::MatrixXd basis; // rows x candidates
    Rows target;           // rows x 36
};

// The projected fast gradient (FISTA with adaptive restart) on
// |basis X - target|^2 over symmetric PSD X_k.
std::vector<Matrix6d> solve(const Design &d) {
    // Columns of unit norm: a positive scale per filter keeps each matrix's
    // cone, and the gradient's steps no longer crawl along the small ones.
    const Eigen::Index m = d.basis.cols();
    const Eigen::VectorXd scale =
        d.basis.colwise().norm().transpose().cwiseMax(1e-300).cwiseInverse();
    const Eigen::MatrixXd B = d.basis * scale.asDiagonal();
    const Eigen::MatrixXd G = B.transpose() * B;
    const Rows C = B.transpose() * d.target;
    const double L = 2.0 * Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(G, Eigen::EigenvaluesOnly)
                               .eigenvalues()
                               .maxCoeff();
    auto project = [&](Rows &X) {
        for (Eigen::Index k = 0; k < m; ++k) {
            Matrix6d p = Eigen::Map<const Matrix6d>(X.row(k).data());
            p = project_psd(p);
            X.row(k) = Eigen::Map<const Eigen::Matrix<double, 1, 36>>(p.data());
        }
    };
    // A start near the answer: the unconstrained least squares, projected.
    Rows X = (G + 1e-12 * G.trace() / static_cast<double>(m) * Eigen::MatrixXd::Identity(m, m))
                 .ldlt()
                 .solve(C);
    project(X);
    Rows Y = X, Xn(m, 36);
    double t = 1, last = INFINITY;
    auto objective = [&](const Rows &Z) {
        return (Z.transpose() * G * Z).trace() - 2.0 * (Z.transpose() * C).trace();
    };
    for (int it = 0; it < 20000; ++it) {
        Xn = Y - (2.0 / L) * (G * Y - C);
        project(Xn);
        const double f = objective(Xn);
        if (f > last) { // restart the momentum where it overshoots
            t = 1;
            Y = X;
            continue;
        }
        const double tn = 0.5 * (1 + std::sqrt(1 + 4 * t * t));
        Y = Xn + ((t - 1) / tn) * (Xn - X);
        const bool converged = std::fabs(last - f) <= 1e-13 * std::fabs(f);
        X = Xn;
        t = tn;
        last = f;
        if (converged) break;
    }
    std::vector<Matrix6d> out(static_cast<size_t>(m));
    for (Eigen::Index k = 0; k < m; ++k)
        out[static_cast<size_t>(k)] = scale[k] * Eigen::Map<const Matrix6d>(X.row(k).data());
    return out;
}

using CMatrix6d = Eigen::Matrix<std::complex<double>, 6, 6>;

// The kernel, scaled so that each mode counts alike, on its trapezoidal weights.
struct Samples {
    std::vector<Matrix6d> K; // symmetric part
    std::vector<double> weight;
    double h = 0;
    std::array<bool, 6> live{}; // the modes with memory
    double span() const { return h * static_cast<double>(K.size() - 1); }
};

// The band: below `band` the trace's cosine transform, B(w), holds 99.99 % of
// its energy; the filters go half as far again, to `top`.
struct Band {
    double band, top;
};
Band band_of(const Samples &s) {
    const double nyquist = std::numbers::pi / s.h;
    const int M = 400;
    std::vector<double> energy(M);
    double total = 0;
    for (int j = 0; j < M; ++j) {
        const double w = nyquist * (j + 0.5) / M;
        double re = 0;
        for (size_t n = 0; n < s.K.size(); ++n)
            re += s.K[n].trace() * s.weight[n] * std::cos(w * s.h * static_cast<double>(n));
        energy[static_cast<size_t>(j)] = re * re;
        total += energy[static_cast<size_t>(j)];
    }
    double acc = 0;
    for (int j = 0; j < M; ++j) {
        acc += energy[static_cast<size_t>(j)];
        if (acc >= 0.9999 * total) {
            const double band = nyquist * (j + 1) / M;
            return {band, std::min(nyquist, 1.5 * band)};
        }
    }
    return {nyquist, nyquist};
}

// The kernel's transfer function K(iw) = int K(t) e^{-iwt} dt = B(w) + iw(A_inf - A(w))
// on a geometric grid of frequencies from top / 300 to top, and the weight each
// frequency gets: the inverse square of the kernel's size there, floored at a
// hundredth of its largest. The load a sea puts on a body is as accurate as
// the transfer function is relative to itself where that sea lives, on the
// flanks of B(w) as at its peak.
constexpr double kFloor = 0.01;
struct Spectrum {
    std::vector<double> omega, weight;
    std::vector<CMatrix6d> K;
    std::vector<std::array<double, 6>> size; // |K_ii(iw)|
    std::array<double, 6> largest{};         // over the grid
};
Spectrum spectrum_of(const Samples &s, double top, double ratio) {
    Spectrum sp;
    for (double w = top; w >= top / 300; w /= ratio) sp.omega.push_back(w);
    std::reverse(sp.omega.begin(), sp.omega.end());
    const size_t J = sp.omega.size(), N = s.K.size();
    const double h = s.h, T = s.span();
    // Euler and Maclaurin's end corrections: the trapezoidal sum of a kernel
    // that starts at K(0) != 0 is off by (w h)^2 / 12 of it at w.
    const Matrix6d d0 = (-3 * s.K[0] + 4 * s.K[1] - s.K[2]) / (2 * h);
    const Matrix6d dT = (3 * s.K[N - 1] - 4 * s.K[N - 2] + s.K[N - 3]) / (2 * h);
    sp.K.resize(J);
    sp.size.resize(J);
    double biggest = 0;
    for (size_t j = 0; j < J; ++j) {
        const double w = sp.omega[j];
        CMatrix6d acc = CMatrix6d::Zero();
        for (size_t n = 0; n < N; ++n) {
            const double t = h * static_cast<double>(n);
            acc += (s.weight[n] * std::complex<double>(std::cos(w * t), -std::sin(w * t))) *
                   s.K[n].cast<std::complex<double>>();
        }
        const std::complex<double> iw(0, w), end = std::exp(std::complex<double>(0, -w * T));
        acc += (h * h / 12) *
               (d0.cast<std::complex<double>>() - iw * s.K[0].cast<std::complex<double>>());
        acc -= (h * h / 12) * end *
               (dT.cast<std::complex<double>>() - iw * s.K[N - 1].cast<std::complex<double>>());
        sp.K[j] = acc;
        for (size_t i = 0; i < 6; ++i) {
            sp.size[j][i] =
                std::abs(acc(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)));
            sp.largest[i] = std::max(sp.largest[i], sp.size[j][i]);
        }
    }
    for (double v : sp.largest) biggest = std::max(biggest, v);
    sp.weight.resize(J);
    for (size_t j = 0; j < J; ++j) {
        const double r = *std::max_element(sp.size[j].begin(), sp.size[j].end());
        sp.weight[j] = 1.0 / (r * r + kFloor * kFloor * biggest * biggest);
    }
    return sp;
}

// The real and imaginary parts of each frequency as two rows.
Design design_of(const Spectrum &sp, const std::vector<Term> &dict) {
    const size_t J = sp.omega.size();
    Design d;
    d.basis.resize(static_cast<Eigen::Index>(2 * J), static_cast<Eigen::Index>(dict.size()));
    d.target.resize(static_cast<Eigen::Index>(2 * J), 36);
    for (size_t j = 0; j < J; ++j) {
        const double sw = std::sqrt(sp.weight[j]);
        const auto re = static_cast<Eigen::Index>(2 * j), im = re + 1;
        for (size_t k = 0; k < dict.size(); ++k) {
            const std::complex<double> g = dict[k].transform(sp.omega[j]);
            d.basis(re, static_cast<Eigen::Index>(k)) = sw * g.real();
            d.basis(im, static_cast<Eigen::Index>(k)) = sw * g.imag();
        }
        const Matrix6d kr = sp.K[j].real(), ki = sp.K[j].imag();
        d.target.row(re) = sw * Eigen::Map<const Eigen::Matrix<double, 1, 36>>(kr.data());
        d.target.row(im) = sw * Eigen::Map<const Eigen::Matrix<double, 1, 36>>(ki.data());
    }
    return d;
}

// The filters that the kernel's quadratic forms need (non-negative least
// squares on each alone), then the matrices on their union, positive
// semidefinite.
std::vector<Term> fit_on(const Spectrum &sp, const std::array<bool, 6> &live,
                         std::vector<Term> dict) {
    Design all = design_of(sp, dict);
    const Eigen::VectorXd unit =
        all.basis.colwise().norm().transpose().cwiseMax(1e-300).cwiseInverse();
    all.basis = all.basis * unit.asDiagonal();
    const Eigen::MatrixXd gram = all.basis.transpose() * all.basis;
    std::vector<bool> used(dict.size(), false);
    auto select = [&](const Eigen::VectorXd &b) {
        if (!(b.norm() > 0)) return;
        const Eigen::VectorXd x = nnls(gram, all.basis.transpose() * b);
        for (size_t k = 0; k < dict.size(); ++k)
            used[k] = used[k] || x[static_cast<Eigen::Index>(k)] > 0;
    };
    // The form along each mode, and along each coupled pair's diagonals
    // e_i +- e_j: each is a non-negative sum of the filters, and together they
    // need what the couplings need.
    for (int i = 0; i < 6; ++i) {
        if (!live[static_cast<size_t>(i)]) continue;
        select(all.target.col(7 * i));
        for (int j = i + 1; j < 6; ++j) {
            if (!live[static_cast<size_t>(j)]) continue;
            const Eigen::VectorXd c = all.target.col(i + 6 * j);
            if (!(c.norm() > 1e-6 * all.target.col(7 * i).norm())) continue;
            const Eigen::VectorXd d = all.target.col(7 * i) + all.target.col(7 * j);
            select(d + 2 * c);
            select(d - 2 * c);
        }
    }
    std::vector<Term> active;
    for (size_t k = 0; k < dict.size(); ++k)
        if (used[k]) active.push_back(dict[k]);
    const std::vector<Matrix6d> X = solve(design_of(sp, active));
    double biggest = 0;
    for (const Matrix6d &x : X) biggest = std::max(biggest, x.norm());
    std::vector<Term> kept;
    for (size_t k = 0; k < active.size(); ++k)
        if (X[k].norm() > 1e-9 * biggest) {
            active[k].P = X[k];
            kept.push_back(active[k]);
        }
    return kept;
}

// The kernel's error in time over its samples, relative.
double time_error(const Samples &s, const std::vector<Term> &terms) {
    double e2 = 0, norm2 = 0;
    for (size_t n = 0; n < s.K.size(); ++n) {
        Matrix6d r = s.K[n];
        for (const Term &t : terms) r -= t.g(s.h * static_cast<double>(n)) * t.P;
        e2 += s.weight[n] * r.squaredNorm();
        norm2 += s.weight[n] * s.K[n].squaredNorm();
    }
    return std::sqrt(e2 / norm2);
}

// Each diagonal transfer function's error relative to its own size there
// (floored as the weights are), up to the band.
double frequency_error(const Spectrum &sp, double band, const std::array<bool, 6> &live,
                       const std::vector<Term> &terms) {
    double worst = 0;
    for (size_t j = 0; j < sp.omega.size() && sp.omega[j] <= band; ++j) {
        std::array<std::complex<double>, 6> fitted{};
        for (const Term &t : terms) {
            const std::complex<double> g = t.transform(sp.omega[j]);
            for (int i = 0; i < 6; ++i) fitted[static_cast<size_t>(i)] += t.P(i, i) * g;
        }
        for (int i = 0; i < 6; ++i) {
            const auto u = static_cast<size_t>(i);
            if (!live[u] || !(sp.largest[u] > 0)) continue;
            const double ref = std::max(sp.size[j][u], kFloor * sp.largest[u]);
            worst = std::max(worst, std::abs(fitted[u] - sp.K[j](i, i)) / ref);
        }
    }
    return worst;
}

} // namespace

Fit fit_kernel(const std::vector<Matrix6d> &samples, double h, double tolerance) {
    Fit out;
    for (const Matrix6d &k : samples)
        if (!k.allFinite()) throw std::invalid_argument("the kernel has a non-finite sample");
    if (samples.size() < 4) throw std::invalid_argument("the kernel has fewer than 4 samples");
    out.length = h * static_cast<double>(samples.size() - 1);
    // Each mode counts alike: K_ij / (s_i s_j), s_i^2 the largest |K_ii|.
    Eigen::Matrix<double, 6, 1> s2 = Eigen::Matrix<double, 6, 1>::Zero();
    for (const Matrix6d &k : samples) s2 = s2.cwiseMax(k.diagonal().cwiseAbs());
    const double top = s2.maxCoeff();
    if (!(top > 0)) {
        out.met = true;
        return out;
    }
    const Eigen::Matrix<double, 6, 1> s = s2.cwiseMax(1e-6 * top).cwiseSqrt();
    const Matrix6d inv = (s * s.transpose()).cwiseInverse();
    Samples k;
    k.h = h;
    k.K.resize(samples.size());
    for (size_t n = 0; n < samples.size(); ++n) {
        const Matrix6d m = samples[n].cwiseProduct(inv);
        k.K[n] = 0.5 * (m + m.transpose());
    }
    k.weight.assign(samples.size(), h);
    k.weight.front() = k.weight.back() = 0.5 * h;
    for (int i = 0; i < 6; ++i) k.live[static_cast<size_t>(i)] = s2[i] >= 1e-6 * top;
    const Band band = band_of(k);
    // Finer until the tolerance is met; the grid the fit is made and judged on
    // steps by half a filter's half-width, so that no peak falls between.
    bool have = false;
    for (const double step : {0.04, 0.02, 0.01, 1.0 / 150, 0.005}) {
        const Spectrum sp = spectrum_of(k, band.top, 1 + step / 2);
        std::vector<Term> terms = fit_on(sp, k.live, dictionary(k.span(), band.top, step));
        const double e =
            std::max(time_error(k, terms), frequency_error(sp, band.band, k.live, terms));
        if (!have || e < out.error) {
            out.terms = std::move(terms);
            out.error = e;
            have = true;
        }
        if (out.error <= tolerance) break;
    }
    out.met = out.error <= tolerance;
    for (Term &t : out.terms) t.P = t.P.cwiseProduct(s * s.transpose()); // back to the units
    return out;
}

Stepper::Stepper(const Fit &fit, double dt) {
    for (const Term &t : fit.terms) {
        size_t p = 0;
        while (p < poles.size() && !(poles[p].a == t.a && poles[p].w == t.w)) ++p;
        if (p == poles.size()) {
            const std::complex<double> lam(-t.a, t.w), x = lam * dt, E = std::exp(x);
            // I0 = (E - 1)/lam, I1 = (E - 1 - x)/lam^2, in series where x is small.
            std::complex<double> I0, I1;
            if (std::abs(x) < 1e-3) {
                I0 = dt * (1.0 + x / 2.0 + x * x / 6.0 + x * x * x / 24.0);
                I1 = dt * dt * (0.5 + x / 6.0 + x * x / 24.0 + x * x * x / 120.0);
            } else {
                I0 = (E - 1.0) / lam;
                I1 = (E - 1.0 - x) / (lam * lam);
            }
            // z(h) = E z(0) + int_0^h e^{lam (h - s)} v(s) ds, v linear from v0 to v1.
            poles.push_back({t.a, t.w, E, I0 - I1 / dt, I1 / dt, t.w != 0, state_size});
            state_size += t.w != 0 ? 12 : 6;
        }
        pole_of_term.push_back(p);
        im_factor.push_back(t.w != 0 ? t.sign * t.a / t.w : 0.0);
        P.push_back(t.P);
    }
}

bool Stepper::step(const double *velocity, double *state, double *force) const {
    for (int i = 0; i < 6; ++i)
        if (!std::isfinite(velocity[i])) return false;
    for (const Pole &q : poles) {
        const size_t at = q.offset;
        for (int i = 0; i < 6; ++i) {
            if (q.complex_pole) {
                const std::complex<double> z(state[at + 2 * i], state[at + 2 * i + 1]);
                const std::complex<double> zn = q.E * z + q.W0 * state[i] + q.W1 * velocity[i];
                state[at + 2 * i] = zn.real();
                state[at + 2 * i + 1] = zn.imag();
            } else {
                state[at + i] =
                    q.E.real() * state[at + i] + q.W0.real() * state[i] + q.W1.real() * velocity[i];
            }
        }
    }
    for (int i = 0; i < 6; ++i) state[i] = velocity[i];
    Eigen::Matrix<double, 6, 1> f = Eigen::Matrix<double, 6, 1>::Zero();
    for (size_t k = 0; k < P.size(); ++k) {
        const size_t p = pole_of_term[k], o = poles[p].offset;
        Eigen::Matrix<double, 6, 1> y;
        for (int i = 0; i < 6; ++i)
            y[i] = poles[p].complex_pole ? state[o + 2 * i] + im_factor[k] * state[o + 2 * i + 1]
                                         : state[o + i];
        f -= P[k] * y;
    }
    for (int i = 0; i < 6; ++i) force[i] = f[i];
    return true;
}

} // namespace undertow::radiation
