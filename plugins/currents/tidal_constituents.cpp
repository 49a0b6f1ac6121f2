#include "undertow/currents/tidal_constituents.hpp"

#include <cmath>

namespace undertow::currents {

namespace {

// Rates of the Doodson arguments in degrees per mean solar hour:
// τ (mean lunar time), s (Moon), h (Sun), p (lunar perigee), N' = -N (node),
// p1 (solar perigee).
constexpr double kRates[6] = {14.4920521, 0.5490165, 0.0410686, 0.0046418, 0.0022064, 0.0000020};

const std::vector<Constituent> &table() {
    static const std::vector<Constituent> t = [] {
        struct Row {
            const char *name;
            int d[6];
            double phase;
        };
        // Phases (multiples of 90 deg) follow Schureman's V: with τ = T + h - s
        // and T the hour angle of the mean Sun, K1 = T + h - 90, O1 = T - 2s + h + 90.
        const Row rows[] = {
            {"M2", {2, 0, 0, 0, 0, 0}, 0},
            {"S2", {2, 2, -2, 0, 0, 0}, 0},
            {"N2", {2, -1, 0, 1, 0, 0}, 0},
            {"K2", {2, 2, 0, 0, 0, 0}, 0},
            {"K1", {1, 1, 0, 0, 0, 0}, -90},
            {"O1", {1, -1, 0, 0, 0, 0}, 90},
            {"P1", {1, 1, -2, 0, 0, 0}, 90},
            {"Q1", {1, -2, 0, 1, 0, 0}, 90},
            {"M4", {4, 0, 0, 0, 0, 0}, 0},
            {"MS4", {4, 2, -2, 0, 0, 0}, 0},
            {"M6", {6, 0, 0, 0, 0, 0}, 0},
            {"MN4", {4, -1, 0, 1, 0, 0}, 0},
            {"S4", {4, 4, -4, 0, 0, 0}, 0},
            {"2N2", {2, -2, 0, 2, 0, 0}, 0},
            {"MU2", {2, -2, 2, 0, 0, 0}, 0},
            {"NU2", {2, -1, 2, -1, 0, 0}, 0},
            {"L2", {2, 1, 0, -1, 0, 0}, 180},
            {"T2", {2, 2, -3, 0, 0, 1}, 0},
            {"J1", {1, 2, 0, -1, 0, 0}, -90},
            {"OO1", {1, 3, 0, 0, 0, 0}, -90},
            {"M3", {3, 0, 0, 0, 0, 0}, 0},
            {"MM", {0, 1, 0, -1, 0, 0}, 0},
            {"MF", {0, 2, 0, 0, 0, 0}, 0},
            {"MSF", {0, 2, -2, 0, 0, 0}, 0},
            {"SSA", {0, 0, 2, 0, 0, 0}, 0},
            {"SA", {0, 0, 1, 0, 0, 0}, 0},
            // Compound and shallow-water tides, each the sum of its parents'
            // arguments (MK3 = M2 + K1, 2MK3 = 2 M2 - K1, ...).
            {"MK3", {3, 1, 0, 0, 0, 0}, -90},
            {"2MK3", {3, -1, 0, 0, 0, 0}, 90},
            {"SN4", {4, 1, -2, 1, 0, 0}, 0},
            {"MK4", {4, 2, 0, 0, 0, 0}, 0},
            {"S6", {6, 6, -6, 0, 0, 0}, 0},
            {"2MS6", {6, 2, -2, 0, 0, 0}, 0},
            {"2MN6", {6, -1, 0, 1, 0, 0}, 0},
            {"M8", {8, 0, 0, 0, 0, 0}, 0},
            {"LDA2", {2, 1, -2, 1, 0, 0}, 180},
            {"EPS2", {2, -3, 2, 1, 0, 0}, 0},
            {"R2", {2, 2, -1, 0, 0, -1}, 180},
            {"MSN2", {2, 3, -2, -1, 0, 0}, 0},
        };
        std::vector<Constituent> out;
        for (const Row &r : rows) {
            Constituent c{r.name, 0.0, {}, r.phase};
            for (int i = 0; i < 6; ++i) {
                c.doodson[i] = r.d[i];
                c.speed_deg_per_hour += r.d[i] * kRates[i];
            }
            out.push_back(c);
        }
        return out;
    }();
    return t;
}

// Mean longitudes (deg) at a UTC instant, Julian centuries T from J2000.0
// (Meeus, Astronomical Algorithms, ch. 47 and 25; terms beyond T dropped).
struct Longitudes {
    double tau, s, h, p, Nprime, p1, N;
};

Longitudes longitudes(double unix_s) {
    const double days = unix_s / 86400.0 - 10957.5; // since 2000-01-01T12:00Z
    const double T = days / 36525.0;
    Longitudes L{};
    L.s = 218.3164477 + 481267.88123421 * T;
    L.h = 280.46646 + 36000.76983 * T;
    L.p = 83.3532465 + 4069.0137287 * T;
    L.N = 125.04452 - 1934.136261 * T;
    L.Nprime = -L.N;
    L.p1 = 282.93735 + 1.71946 * T;
    const double hours_utc = std::fmod(unix_s / 3600.0, 24.0);
    L.tau = 15.0 * hours_utc + 180.0 + L.h - L.s; // hour angle of the mean Moon
    return L;
}

} // namespace

const Constituent *find_constituent(const std::string &name) {
    for (const Constituent &c : table())
        if (c.name == name) return &c;
    return nullptr;
}

std::vector<std::string> constituent_names() {
    std::vector<std::string> n;
    for (const Constituent &c : table()) n.push_back(c.name);
    return n;
}

double astronomical_argument_deg(const Constituent &c, double unix_s) {
    const Longitudes L = longitudes(unix_s);
    const double a[6] = {L.tau, L.s, L.h, L.p, L.Nprime, L.p1};
    double v = c.phase_deg;
    for (int i = 0; i < 6; ++i) v += c.doodson[i] * std::fmod(a[i], 360.0);
    return std::fmod(std::fmod(v, 360.0) + 360.0, 360.0);
}

constexpr double kObliquity = 23.4523 * M_PI / 180.0;       // of the ecliptic, ω
constexpr double kLunarInclination = 5.1453 * M_PI / 180.0; // of the Moon's orbit to it, i

void nodal_correction(const Constituent &c, double unix_s, double &f, double &u) {
    const double N = longitudes(unix_s).N * M_PI / 180.0;
    const double c1 = std::cos(N), c2 = std::cos(2 * N), c3 = std::cos(3 * N);
    const double s1 = std::sin(N), s2 = std::sin(2 * N), s3 = std::sin(3 * N);
    const double fM2 = 1.0004 - 0.0373 * c1 + 0.0002 * c2, uM2 = -2.14 * s1;
    const double fK1 = 1.0060 + 0.1150 * c1 - 0.0088 * c2 + 0.0006 * c3;
    const double uK1 = -8.86 * s1 + 0.68 * s2 - 0.07 * s3;
    const double fO1 = 1.0089 + 0.1871 * c1 - 0.0147 * c2 + 0.0014 * c3;
    const double uO1 = 10.80 * s1 - 1.34 * s2 + 0.19 * s3;
    const std::string &n = c.name;
    f = 1.0;
    u = 0.0;
    const double fK2 = 1.0241 + 0.2863 * c1 + 0.0083 * c2 - 0.0015 * c3;
    const double uK2 = -17.74 * s1 + 0.68 * s2 - 0.04 * s3;
    if (n == "M2" || n == "N2" || n == "2N2" || n == "MU2" || n == "NU2" || n == "MS4" ||
        n == "SN4" || n == "LDA2" || n == "EPS2") {
        f = fM2, u = uM2;
    } else if (n == "L2") {
        // L2's factor turns with the lunar perigee as well as the node
        // (Schureman 1958, eqs. 213-215): M2's times 1/Ra, its phase less R.
        // M2's alone was 12 % off over 2016-17 (UTide's 1.153 against 1.032).
        const double p = longitudes(unix_s).p;
        const double incl = std::acos(std::cos(kObliquity) * std::cos(kLunarInclination) -
                                      std::sin(kObliquity) * std::sin(kLunarInclination) * c1);
        const double nu = 12.94 * s1 - 1.34 * s2 + 0.19 * s3, xi = nu - 1.07 * s1;
        const double P2 = 2 * (p - xi) * M_PI / 180.0, t2 = std::pow(std::tan(incl / 2), 2);
        f = fM2 * std::sqrt(1 - 12 * t2 * std::cos(P2) + 36 * t2 * t2);
        u = uM2 - std::atan2(std::sin(P2), 1 / (6 * t2) - std::cos(P2)) * 180.0 / M_PI;
    } else if (n == "K2") {
        f = fK2, u = uK2;
    } else if (n == "MK3") { // a compound takes the product of its parents' factors
        f = fM2 * fK1, u = uM2 + uK1;
    } else if (n == "2MK3") {
        f = fM2 * fM2 * fK1, u = 2 * uM2 - uK1;
    } else if (n == "MK4") {
        f = fM2 * fK2, u = uM2 + uK2;
    } else if (n == "2MS6") { // MSN2 = M2 + S2 - N2 keeps f = 1, u = 0: M2's cancel
        f = fM2 * fM2, u = 2 * uM2;
    } else if (n == "2MN6") {
        f = fM2 * fM2 * fM2, u = 3 * uM2;
    } else if (n == "M8") {
        f = std::pow(fM2, 4), u = 4 * uM2;
    } else if (n == "K1") {
        f = fK1, u = uK1;
    } else if (n == "O1" || n == "Q1") {
        f = fO1, u = uO1;
    } else if (n == "J1") {
        f = 1.1029 + 0.1676 * c1 - 0.0170 * c2 + 0.0016 * c3;
        u = -12.94 * s1 + 1.34 * s2 - 0.19 * s3;
    } else if (n == "OO1") {
        f = 1.1027 + 0.6504 * c1 + 0.0317 * c2 - 0.0014 * c3;
        u = -36.68 * s1 + 4.02 * s2 - 0.57 * s3;
    } else if (n == "M4" || n == "MN4") {
        f = fM2 * fM2, u = 2 * uM2;
    } else if (n == "M6") {
        f = fM2 * fM2 * fM2, u = 3 * uM2;
    } else if (n == "M3") {
        f = std::pow(fM2, 1.5), u = 1.5 * uM2;
    } else if (n == "MM") {
        f = 1.0 - 0.1300 * c1 + 0.0013 * c2;
    } else if (n == "MF") {
        f = 1.0429 + 0.4135 * c1 - 0.004 * c2;
        u = -23.74 * s1 + 2.68 * s2 - 0.38 * s3;
    } else if (n == "MSF") {
        f = fM2, u = -uM2;
    }
}

} // namespace undertow::currents
