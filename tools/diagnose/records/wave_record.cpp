#include "records/wave_record.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <tuple>

#include <Eigen/Dense>

#include "records/csv_table.hpp"
#include "undertow/sdk/error.hpp"
#include "undertow/sdk/regular_file.hpp"
#include "undertow/waves/linear_wave.hpp"

namespace undertow::diagnose {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr const char *kFrequencyHeader =
    "omega_rad_s,wave_amplitude_m,heading_deg,water_depth_m,submergence_m,speed_m_s,mode,"
    "amplitude,phase_deg";
constexpr const char *kSeriesHeader = "t_s,eta_m and any of fx_N,fy_N,fz_N,mx_Nm,my_Nm,mz_Nm";
constexpr const char *kLoadColumns[6][2] = {{"fx", "N"},  {"fy", "N"},  {"fz", "N"},
                                            {"mx", "Nm"}, {"my", "Nm"}, {"mz", "Nm"}};

[[noreturn]] void fail(const std::string &file, const std::string &what) {
    throw Error(ENV_ERROR, file + ": " + what);
}

// A depth cell or condition: metres, or inf for deep water.
bool parse_depth(const std::string &s, double &h) {
    if (s == "inf" || s == "infinity" || s == "deep") {
        h = std::numeric_limits<double>::infinity();
        return true;
    }
    return parse_number(s, h) && std::isfinite(h) && h > 0;
}

WaveRecord read_frequency_table(const std::string &path, std::istream &in) {
    const CsvTable t(path, in,
                     {{"omega", "rad_s"},
                      {"wave_amplitude", "m"},
                      {"heading", "deg"},
                      {"water_depth", "m"},
                      {"submergence", "m"},
                      {"speed", "m_s"},
                      {"mode", ""},
                      {"amplitude", ""},
                      {"phase", "deg"},
                      {"amplitude_std", "", false}},
                     kFrequencyHeader);
    WaveRecord r;
    r.file = path;
    for (size_t i = 0; i < t.size(); ++i) {
        WaveMeasurement m;
        m.omega = t.number(i, "omega");
        if (!(m.omega > 0 && m.omega <= 1000))
            t.fail(i, "omega", "omega must be in (0, 1000] rad/s");
        m.wave_amplitude = t.number(i, "wave_amplitude");
        if (!(m.wave_amplitude > 0))
            t.fail(i, "wave_amplitude", "the wave amplitude must be > 0 m");
        m.heading = t.number(i, "heading") * kDeg;
        if (!parse_depth(t.text(i, "water_depth"), m.depth))
            t.fail(i, "water_depth",
                   "\"" + t.text(i, "water_depth") +
                       "\" is not a depth in m (> 0, or inf for deep water)");
        m.submergence = t.number(i, "submergence");
        if (!(m.submergence > 0) || m.submergence >= m.depth)
            t.fail(i, "submergence", "the body origin must lie between the surface and the bottom");
        m.speed = t.number(i, "speed");
        if (std::fabs(m.speed) > 100)
            t.fail(i, "speed", "a speed beyond 100 m/s is not a vehicle's");
        const std::string &mode = t.text(i, "mode");
        const auto *it = std::find_if(std::begin(kWaveModes), std::end(kWaveModes),
                                      [&](const char *n) { return mode == n; });
        if (it == std::end(kWaveModes))
            t.fail(i, "mode", "\"" + mode + "\" is not a mode (surge sway heave roll pitch yaw)");
        m.mode = static_cast<int>(it - std::begin(kWaveModes));
        const double a = t.number(i, "amplitude");
        if (a < 0) t.fail(i, "amplitude", "an amplitude is not negative");
        m.load = std::polar(a, t.number(i, "phase") * kDeg);
        if (t.has("amplitude_std")) {
            m.load_std = t.number(i, "amplitude_std");
            if (!(m.load_std >= 0))
                t.fail(i, "amplitude_std", "a standard deviation is not negative");
        }
        m.line = t.line(i);
        r.rows.push_back(m);
    }
    if (r.rows.empty()) fail(path, "no measurements after the header");
    return r;
}

// The conditions of a time series, each a number in its unit; omega may
// list several frequencies.
struct SeriesConditions {
    double heading = 0, speed = 0, submergence = 0, depth = 0;
    std::vector<double> omegas;
    size_t line_omega = 0;
};

SeriesConditions read_series_conditions(const std::string &path, const CsvTable &t) {
    SeriesConditions sc;
    const auto &cond = t.conditions();
    const char *known[] = {"omega_rad_s", "heading_deg", "water_depth_m", "submergence_m",
                           "speed_m_s"};
    for (const auto &kv : cond)
        if (std::find_if(std::begin(known), std::end(known),
                         [&](const char *k) { return kv.first == k; }) == std::end(known))
            fail(path, "row " + std::to_string(kv.second.second) + ": unknown condition \"" +
                           kv.first +
                           "\" (expected omega_rad_s, heading_deg, water_depth_m, submergence_m, "
                           "speed_m_s)");
    auto need = [&](const char *key) -> const std::pair<std::string, size_t> & {
        auto it = cond.find(key);
        if (it == cond.end())
            fail(path,
                 std::string("missing condition line \"# ") + key + ": ...\" before the header");
        return it->second;
    };
    auto number = [&](const char *key) {
        const auto &[s, line] = need(key);
        double v = 0;
        if (!parse_number(s, v) || !std::isfinite(v))
            fail(path,
                 "row " + std::to_string(line) + ": " + key + " \"" + s + "\" is not a number");
        return v;
    };
    const double heading = number("heading_deg") * kDeg, speed = number("speed_m_s");
    sc.heading = heading, sc.speed = speed;
    if (std::fabs(speed) > 100)
        fail(path, "row " + std::to_string(need("speed_m_s").second) +
                       ": a speed beyond 100 m/s is not a vehicle's");
    const double submergence = number("submergence_m");
    sc.submergence = submergence;
    double depth = 0;
    const auto &[depth_text, depth_line] = need("water_depth_m");
    if (!parse_depth(depth_text, depth))
        fail(path, "row " + std::to_string(depth_line) + ": water_depth_m \"" + depth_text +
                       "\" is not a depth (> 0 m, or inf)");
    if (!(submergence > 0) || submergence >= depth)
        fail(path, "row " + std::to_string(need("submergence_m").second) +
                       ": the body origin must lie between the surface and the bottom");
    sc.depth = depth;
    std::vector<double> &omegas = sc.omegas;
    {
        const auto &[s, line] = need("omega_rad_s");
        std::string cell;
        std::stringstream ss(s);
        while (ss >> cell) {
            if (!cell.empty() && cell.back() == ',') cell.pop_back();
            double w = 0;
            if (!parse_number(cell, w) || !(w > 0 && w <= 1000))
                fail(path, "row " + std::to_string(line) + ": omega_rad_s \"" + cell +
                               "\" is not a frequency in (0, 1000]");
            omegas.push_back(w);
        }
    }
    sc.line_omega = need("omega_rad_s").second;
    return sc;
}

// Each part must hold two periods of the slowest encounter, resolve every
// pair of encounter frequencies (Rayleigh) and hold ten samples an unknown.
void check_part(const std::string &path, int part, double span, size_t samples,
                const SeriesConditions &sc, const std::vector<double> &we, size_t unknowns) {
    const std::vector<double> &omegas = sc.omegas;
    const size_t nf = omegas.size(), line_omega = sc.line_omega;
    for (size_t i = 0; i < nf; ++i) {
        if (std::fabs(we[i]) * span < 4 * std::numbers::pi)
            fail(path, std::string("the ") + (part ? "held-out" : "training") + " part spans " +
                           std::to_string(span) + " s: too short to fit the wave of " +
                           std::to_string(omegas[i]) + " rad/s (two encounter periods needed)");
        for (size_t j = 0; j < i; ++j)
            if (std::fabs(std::fabs(we[i]) - std::fabs(we[j])) * span < 2 * std::numbers::pi)
                fail(path, "row " + std::to_string(line_omega) + ": the waves of " +
                               std::to_string(omegas[j]) + " and " + std::to_string(omegas[i]) +
                               " rad/s are met too close in frequency to tell apart in the " +
                               (part ? "held-out" : "training") + " part");
    }
    if (samples < 10 * unknowns)
        fail(path, std::string("the ") + (part ? "held-out" : "training") + " part has " +
                       std::to_string(samples) + " samples, too few to fit (need " +
                       std::to_string(10 * unknowns) + ")");
}

// The mean and each encounter frequency's cos and sin by least squares
// (column-pivoted QR) on samples [b, e), for the elevation and each load
// channel: a row per channel and frequency, the load per unit of the fitted
// wave amplitude, in the crest's phase.
void fit_part(const std::string &path, int part, size_t b, size_t e,
              const std::vector<double> &time, const std::vector<double> &eta,
              const std::vector<std::vector<double>> &load, const std::vector<int> &modes,
              const SeriesConditions &sc, const std::vector<double> &we, WaveRecord &r) {
    const size_t nf = sc.omegas.size(), unknowns = 2 * nf + 1;
    Eigen::MatrixXd X(e - b, unknowns);
    for (size_t i = b; i < e; ++i) {
        X(i - b, 0) = 1;
        for (size_t f = 0; f < nf; ++f) {
            X(i - b, 1 + 2 * f) = std::cos(we[f] * time[i]);
            X(i - b, 2 + 2 * f) = std::sin(we[f] * time[i]);
        }
    }
    const auto qr = X.colPivHouseholderQr();
    auto fit = [&](const std::vector<double> &y) {
        Eigen::VectorXd v(e - b);
        for (size_t i = b; i < e; ++i) v[i - b] = y[i];
        const Eigen::VectorXd c = qr.solve(v);
        // a cos + b sin = Re{(a - i b) e^{i ω_e t}}
        std::vector<std::complex<double>> out(nf);
        for (size_t f = 0; f < nf; ++f) out[f] = {c[1 + 2 * f], -c[2 + 2 * f]};
        return out;
    };
    const auto eta_c = fit(eta);
    for (size_t m = 0; m < modes.size(); ++m) {
        const auto l = fit(load[m]);
        for (size_t f = 0; f < nf; ++f) {
            const double a = std::abs(eta_c[f]);
            if (!(a > 0))
                fail(path,
                     "the elevation has no wave at " + std::to_string(sc.omegas[f]) + " rad/s");
            WaveMeasurement w;
            w.omega = sc.omegas[f];
            w.wave_amplitude = a;
            w.heading = sc.heading;
            w.depth = sc.depth;
            w.submergence = sc.submergence;
            w.speed = sc.speed;
            w.mode = modes[m];
            w.load = l[f] * std::conj(eta_c[f]) / a;
            w.line = sc.line_omega;
            w.part = part;
            r.rows.push_back(w);
        }
    }
}

WaveRecord read_time_series(const std::string &path, std::istream &in, double holdout) {
    std::vector<CsvColumn> schema = {{"t", "s"}, {"eta", "m"}};
    for (const auto &c : kLoadColumns) schema.push_back({c[0], c[1], false});
    const CsvTable t(path, in, schema, kSeriesHeader);
    std::vector<int> modes;
    for (int j = 0; j < 6; ++j)
        if (t.has(kLoadColumns[j][0])) modes.push_back(j);
    if (modes.empty()) fail(path, std::string("no load column (expected ") + kSeriesHeader + ")");

    const SeriesConditions sc = read_series_conditions(path, t);
    const std::vector<double> &omegas = sc.omegas;
    const size_t line_omega = sc.line_omega;
    std::vector<double> we(omegas.size());
    for (size_t i = 0; i < omegas.size(); ++i) {
        const double k = waves::wave_number(omegas[i], sc.depth);
        we[i] = waves::encounter_frequency(omegas[i], k, sc.speed, sc.heading);
        if (!(std::fabs(we[i]) >= 1e-3))
            fail(path, "row " + std::to_string(line_omega) + ": the wave of " +
                           std::to_string(omegas[i]) +
                           " rad/s is met at an encounter frequency of zero: no phase to fit");
    }

    std::vector<double> time(t.size()), eta(t.size());
    std::vector<std::vector<double>> load(modes.size(), std::vector<double>(t.size()));
    for (size_t i = 0; i < t.size(); ++i) {
        time[i] = t.number(i, "t");
        if (i > 0 && !(time[i] > time[i - 1])) t.fail(i, "t", "times must increase");
        eta[i] = t.number(i, "eta");
        for (size_t m = 0; m < modes.size(); ++m)
            load[m][i] = t.number(i, kLoadColumns[modes[m]][0]);
    }
    if (!(holdout >= 0 && holdout < 1))
        fail(path,
             "the held-out fraction must be in (0, 1), or 0 for the whole series as one part");
    const size_t nf = omegas.size(), unknowns = 2 * nf + 1, parts = holdout > 0 ? 2 : 1;
    if (t.size() < parts * 10 * unknowns)
        fail(path, std::to_string(t.size()) + " samples are too few to fit " + std::to_string(nf) +
                       " frequencies on " + (parts == 2 ? "two parts" : "one part") + " (need " +
                       std::to_string(parts * 10 * unknowns) + ")");
    const double split = time.front() + (1 - holdout) * (time.back() - time.front());
    WaveRecord r;
    r.file = path;
    r.time_series = true;
    const size_t cut =
        parts == 1
            ? time.size()
            : static_cast<size_t>(std::lower_bound(time.begin(), time.end(), split) - time.begin());
    for (int part = 0; part < static_cast<int>(parts); ++part) {
        const size_t b = part == 0 ? 0 : cut, e = part == 0 ? cut : time.size();
        if (e < b + 2)
            fail(path, std::string("the ") + (part ? "held-out" : "training") +
                           " part holds fewer than two samples");
        const double span = time[e - 1] - time[b];
        check_part(path, part, span, e - b, sc, we, unknowns);
        fit_part(path, part, b, e, time, eta, load, modes, sc, we, r);
    }
    return r;
}

std::string header_of(std::istream &in) {
    std::string line;
    while (std::getline(in, line)) {
        size_t b = line.find_first_not_of(" \t\r");
        if (b == std::string::npos || line[b] == '#') continue;
        return line.substr(b);
    }
    return "";
}

} // namespace

size_t number_conditions(const WaveRecord &rec, std::vector<size_t> &of) {
    using Key = std::tuple<double, double, double, double, double>;
    std::map<Key, size_t> index;
    for (const WaveMeasurement &m : rec.rows)
        index.emplace(Key{m.depth, m.omega, m.heading, m.speed, m.submergence}, 0);
    size_t k = 0;
    for (auto &entry : index) entry.second = k++;
    of.clear();
    for (const WaveMeasurement &m : rec.rows)
        of.push_back(index.at(Key{m.depth, m.omega, m.heading, m.speed, m.submergence}));
    return index.size();
}

bool looks_like_wave_record(const std::string &path) {
    require_regular_file(path, "data file");
    std::ifstream in(path);
    const std::string h = header_of(in);
    return h.find("omega_rad_s") != std::string::npos || h.find("eta_m") != std::string::npos ||
           h.find("phase_deg") != std::string::npos;
}

WaveRecord read_wave_record(const std::string &path, double holdout) {
    require_regular_file(path, "data file");
    std::ifstream probe(path);
    if (!probe) fail(path, "cannot read the file");
    const std::string h = header_of(probe);
    std::ifstream in(path);
    if (h.rfind("t_s", 0) == 0 || h.find(",eta_m") != std::string::npos || h.rfind("eta_m", 0) == 0)
        return read_time_series(path, in, holdout);
    return read_frequency_table(path, in);
}

} // namespace undertow::diagnose
