#include "radiation_fit.hpp"

#include <algorithm>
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

double Term::cosine_transform(double omega) const {
    // ∫ e^{-at} cos Ωt dt = a / (a² + Ω²); with cos wt or sin wt beside, the
    // sum and difference frequencies.
    if (w == 0) return a / (a * a + omega * omega);
    const double plus = w + omega, minus = w - omega;
    const double c = 0.5 * (a / (a * a + plus * plus) + a / (a * a + minus * minus));
    const double s = 0.5 * (plus / (a * a + plus * plus) + minus / (a * a + minus * minus));
    return c + sign * (a / w) * s;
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

// Candidate filters: lightly damped oscillations (damping ratio 0.02) on a
// grid of frequencies up to w_max, each with both signs of its sine part, and
// real poles on a geometric grid from 1/T to w_max. A kernel is the cosine
// transform of a damping B(w) >= 0; light damping lets the grid follow B(w)
// closely (on the REMUS 100, a ratio of 0.1 fitted its heave kernel to 5 %, 0.02 to 0.7 %).
std::vector<Term> dictionary(double T, double wmax, int n_real, int n_freq) {
    std::vector<Term> d;
    for (int m = 0; m < n_real; ++m) {
        Term t;
        t.a = (1.0 / T) * std::pow(wmax * T, static_cast<double>(m) / (n_real - 1));
        d.push_back(t);
    }
    constexpr double zeta = 0.02;
    for (int j = 0; j < n_freq; ++j) {
        const double w = wmax * (j + 1) / n_freq;
        for (int sign : {1, -1}) {
            Term t;
            t.w = w;
            t.a = zeta * w / std::sqrt(1 - zeta * zeta);
            t.sign = sign;
            d.push_back(t);
        }
    }
    return d;
}

// Lawson and Hanson's non-negative least squares, min |A x - b| with x >= 0.
Eigen::VectorXd nnls(const Eigen::MatrixXd &A, const Eigen::VectorXd &b) {
    const Eigen::Index n = A.cols();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    std::vector<bool> passive(static_cast<size_t>(n), false);
    const double tol = 1e-12 * A.norm() * b.norm();
    for (int outer = 0; outer < 3 * n; ++outer) {
        const Eigen::VectorXd w = A.transpose() * (b - A * x);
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
            Eigen::MatrixXd As(A.rows(), static_cast<Eigen::Index>(idx.size()));
            for (size_t k = 0; k < idx.size(); ++k)
                As.col(static_cast<Eigen::Index>(k)) = A.col(idx[k]);
            const Eigen::VectorXd z = As.colPivHouseholderQr().solve(b);
            if (z.minCoeff() > 0) {
                x.setZero();
                for (size_t k = 0; k < idx.size(); ++k) x[idx[k]] = z[static_cast<Eigen::Index>(k)];
                break;
            }
            double alpha = 1;
            for (size_t k = 0; k < idx.size(); ++k)
                if (z[static_cast<Eigen::Index>(k)] <= 0)
                    alpha =
                        std::min(alpha, x[idx[k]] / (x[idx[k]] - z[static_cast<Eigen::Index>(k)]));
            for (size_t k = 0; k < idx.size(); ++k)
                x[idx[k]] += alpha * (z[static_cast<Eigen::Index>(k)] - x[idx[k]]);
            for (size_t k = 0; k < idx.size(); ++k)
                if (x[idx[k]] <= 1e-15 * x.cwiseAbs().maxCoeff()) {
                    x[idx[k]] = 0;
                    passive[static_cast<size_t>(idx[k])] = false;
                }
        }
    }
    return x;
}

struct Problem {
    std::vector<Matrix6d> K; // scaled, symmetric part
    std::vector<double> weight;
    double h = 0;
};

// The projected fast gradient (FISTA with adaptive restart) on
// sum_n w_n |K_n - sum_k X_k g_k(t_n)|^2 over symmetric PSD X_k.
std::vector<Matrix6d> solve(const Problem &pb, const std::vector<Term> &dict) {
    const size_t m = dict.size(), N = pb.K.size();
    Eigen::MatrixXd g(m, N);
    for (size_t k = 0; k < m; ++k)
        for (size_t n = 0; n < N; ++n) g(k, n) = dict[k].g(pb.h * static_cast<double>(n));
    Eigen::MatrixXd gw = g;
    for (size_t n = 0; n < N; ++n) gw.col(n) *= pb.weight[n];
    const Eigen::MatrixXd G = gw * g.transpose();
    using Rows = Eigen::Matrix<double, Eigen::Dynamic, 36, Eigen::RowMajor>; // a 6 x 6 per row
    Rows Kmat(N, 36);
    for (size_t n = 0; n < N; ++n)
        Kmat.row(n) = Eigen::Map<const Eigen::Matrix<double, 1, 36>>(pb.K[n].data());
    const Rows C = gw * Kmat;
    const double L = 2.0 * Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(G, Eigen::EigenvaluesOnly)
                               .eigenvalues()
                               .maxCoeff();
    // A start near the answer: the unconstrained least squares, projected.
    Rows X = (G + 1e-12 * G.trace() / static_cast<double>(m) *
                      Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(m),
                                                static_cast<Eigen::Index>(m)))
                 .ldlt()
                 .solve(C);
    for (size_t k = 0; k < m; ++k) {
        Matrix6d p = Eigen::Map<const Matrix6d>(X.row(static_cast<Eigen::Index>(k)).data());
        p = project_psd(p);
        X.row(static_cast<Eigen::Index>(k)) =
            Eigen::Map<const Eigen::Matrix<double, 1, 36>>(p.data());
    }
    Rows Y = X, Xn(m, 36);
    double t = 1, last = INFINITY;
    auto objective = [&](const Rows &Z) {
        return (Z.transpose() * G * Z).trace() - 2.0 * (Z.transpose() * C).trace();
    };
    for (int it = 0; it < 20000; ++it) {
        const Rows step = Y - (2.0 / L) * (G * Y - C);
        for (size_t k = 0; k < m; ++k) {
            Matrix6d p = Eigen::Map<const Matrix6d>(step.row(k).data());
            p = project_psd(p);
            Xn.row(k) = Eigen::Map<const Eigen::Matrix<double, 1, 36>>(p.data());
        }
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
    std::vector<Matrix6d> out(m);
    for (size_t k = 0; k < m; ++k) out[k] = Eigen::Map<const Matrix6d>(X.row(k).data());
    return out;
}

} // namespace

Fit fit_kernel(const std::vector<Matrix6d> &samples, double h, double tolerance) {
    Fit out;
    for (const Matrix6d &k : samples)
        if (!k.allFinite()) throw std::invalid_argument("the kernel has a non-finite sample");
    if (samples.size() < 4) throw std::invalid_argument("the kernel has fewer than 4 samples");
    // Each mode counts alike: K_ij / (s_i s_j), s_i^2 the largest |K_ii|.
    Eigen::Matrix<double, 6, 1> s2 = Eigen::Matrix<double, 6, 1>::Zero();
    for (const Matrix6d &k : samples) s2 = s2.cwiseMax(k.diagonal().cwiseAbs());
    const double top = s2.maxCoeff();
    if (!(top > 0)) {
        out.met = true;
        out.length = h * static_cast<double>(samples.size() - 1);
        return out;
    }
    const Eigen::Matrix<double, 6, 1> s = s2.cwiseMax(1e-6 * top).cwiseSqrt();
    const Matrix6d inv = (s * s.transpose()).cwiseInverse();
    std::vector<Matrix6d> scaled(samples.size());
    double peak = 0;
    for (size_t n = 0; n < samples.size(); ++n) {
        scaled[n] = samples[n].cwiseProduct(inv);
        peak = std::max(peak, scaled[n].cwiseAbs().maxCoeff());
    }
    // The span: to one and a half times the last sample above 1e-4 of the peak.
    size_t last = 0;
    for (size_t n = 0; n < scaled.size(); ++n)
        if (scaled[n].cwiseAbs().maxCoeff() > 1e-4 * peak) last = n;
    // The whole span is fitted (light damping must not ring where the kernel
    // has died away); the band is measured where it lives.
    const size_t N = scaled.size();
    const size_t live = std::min(scaled.size(), std::max<size_t>(8, last + last / 2 + 1));
    Problem pb;
    pb.h = h;
    pb.K.assign(scaled.begin(), scaled.begin() + static_cast<long>(N));
    for (Matrix6d &k : pb.K) k = 0.5 * (k + k.transpose()).eval();
    pb.weight.assign(N, h);
    pb.weight.front() = pb.weight.back() = 0.5 * h;
    const double T = h * static_cast<double>(N - 1);
    // The band: where the trace's cosine transform (B(w), compact, where the
    // sine transform of the added mass's change is not) holds 99.99 % of its
    // energy, and half as much again.
    const double nyquist = std::numbers::pi / h;
    const int M = 400;
    std::vector<double> energy(M);
    double total = 0;
    for (int j = 0; j < M; ++j) {
        const double w = nyquist * (j + 0.5) / M;
        double re = 0;
        for (size_t n = 0; n < live; ++n)
            re += pb.K[n].trace() * pb.weight[n] * std::cos(w * h * static_cast<double>(n));
        energy[static_cast<size_t>(j)] = re * re;
        total += energy[static_cast<size_t>(j)];
    }
    double wmax = nyquist, acc = 0;
    for (int j = 0; j < M; ++j) {
        acc += energy[static_cast<size_t>(j)];
        if (acc >= 0.9999 * total) {
            wmax = std::min(nyquist, 1.5 * nyquist * (j + 1) / M);
            break;
        }
    }
    double norm2 = 0;
    for (size_t n = 0; n < N; ++n) norm2 += pb.weight[n] * scaled[n].squaredNorm();
    auto error_of = [&](const std::vector<Term> &terms) {
        double e2 = 0;
        for (size_t n = 0; n < N; ++n) {
            Matrix6d r = scaled[n];
            for (const Term &t : terms) r -= t.g(h * static_cast<double>(n)) * t.P;
            e2 += pb.weight[n] * r.squaredNorm();
        }
        return std::sqrt(e2 / norm2);
    };
    // And in frequency: each diagonal entry's damping B_ii(w), the samples'
    // cosine transform (the kernel has died away within the span), against
    // the fit's over all time, relative to its largest, on the band. A kernel
    // fitted to 1 % within the span can still ripple 6 % in B: its lightly
    // damped filters ring on beyond it.
    const int n_omega = 160;
    std::vector<double> omega(n_omega);
    for (int j = 0; j < n_omega; ++j) omega[static_cast<size_t>(j)] = wmax * (j + 0.5) / n_omega;
    std::vector<std::vector<double>> damping(6);
    for (int i = 0; i < 6; ++i) {
        if (s2[i] < 1e-6 * top) continue;
        std::vector<double> &b = damping[static_cast<size_t>(i)];
        b.assign(n_omega, 0.0);
        for (size_t n = 0; n < N; ++n) {
            const double k = scaled[n](i, i) * pb.weight[n], t = h * static_cast<double>(n);
            for (int j = 0; j < n_omega; ++j)
                b[static_cast<size_t>(j)] += k * std::cos(omega[static_cast<size_t>(j)] * t);
        }
    }
    auto damping_error_of = [&](const std::vector<Term> &terms) {
        double worst = 0;
        for (int i = 0; i < 6; ++i) {
            const std::vector<double> &b = damping[static_cast<size_t>(i)];
            if (b.empty()) continue;
            double largest = 0;
            for (double v : b) largest = std::max(largest, std::fabs(v));
            if (!(largest > 0)) continue;
            for (int j = 0; j < n_omega; ++j) {
                double fitted = 0;
                for (const Term &t : terms)
                    fitted += t.P(i, i) * t.cosine_transform(omega[static_cast<size_t>(j)]);
                worst = std::max(worst, std::fabs(fitted - b[static_cast<size_t>(j)]) / largest);
            }
        }
        return worst;
    };
    // The filters each diagonal entry needs (non-negative least squares on
    // it alone), then the matrices on their union, positive semidefinite.
    bool have = false;
    for (const int n_freq : {48, 96, 160}) {
        const std::vector<Term> dict = dictionary(T, wmax, 8, n_freq);
        Eigen::MatrixXd A(static_cast<Eigen::Index>(N), static_cast<Eigen::Index>(dict.size()));
        for (size_t k = 0; k < dict.size(); ++k)
            for (size_t n = 0; n < N; ++n)
                A(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(k)) =
                    std::sqrt(pb.weight[n]) * dict[k].g(h * static_cast<double>(n));
        std::vector<bool> used(dict.size(), false);
        for (int i = 0; i < 6; ++i) {
            if (s2[i] < 1e-6 * top) continue;
            Eigen::VectorXd b(static_cast<Eigen::Index>(N));
            for (size_t n = 0; n < N; ++n)
                b[static_cast<Eigen::Index>(n)] = std::sqrt(pb.weight[n]) * pb.K[n](i, i);
            const Eigen::VectorXd x = nnls(A, b);
            for (size_t k = 0; k < dict.size(); ++k)
                used[k] = used[k] || x[static_cast<Eigen::Index>(k)] > 0;
        }
        std::vector<Term> active;
        for (size_t k = 0; k < dict.size(); ++k)
            if (used[k]) active.push_back(dict[k]);
        const std::vector<Matrix6d> X = solve(pb, active);
        double largest = 0;
        for (const Matrix6d &x : X) largest = std::max(largest, x.norm());
        std::vector<Term> kept;
        for (size_t k = 0; k < active.size(); ++k)
            if (X[k].norm() > 1e-9 * largest) {
                active[k].P = X[k];
                kept.push_back(active[k]);
            }
        const double e = std::max(error_of(kept), damping_error_of(kept));
        if (!have || e < out.error) {
            out.terms = kept;
            out.error = e;
            have = true;
        }
        if (out.error <= tolerance) break;
    }
    out.met = out.error <= tolerance;
    out.length = T;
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
