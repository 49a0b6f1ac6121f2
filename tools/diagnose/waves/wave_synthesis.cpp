#include "waves/wave_synthesis.hpp"

#include "common/normal_deviate.hpp"

#include "output/output_files.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <random>

#include "undertow/sdk/error.hpp"
#include "waves/wave_model.hpp"

namespace undertow::diagnose {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

} // namespace

WaveTableGrid default_wave_grid() {
    WaveTableGrid g;
    for (int i = 0; i <= 12; ++i) g.omegas.push_back(0.6 + 0.2 * i);
    g.headings_deg = {0, 45, 90, 135, 180};
    g.speeds = {0.0, 1.5};
    g.submergences = {2.0};
    g.modes = {0, 1, 2, 4, 5};
    return g;
}

WaveRecord synthesize_wave_table(const nlohmann::json &config, const WaveTableGrid &grid,
                                 double noise, uint64_t seed) {
    WaveRecord rec;
    rec.file = "synthetic";
    for (double s : grid.submergences)
        for (double U : grid.speeds)
            for (double h : grid.headings_deg)
                for (double w : grid.omegas)
                    for (int m : grid.modes) {
                        WaveMeasurement x;
                        x.omega = w, x.wave_amplitude = grid.wave_amplitude, x.heading = h * kDeg;
                        x.depth = grid.depth, x.submergence = s, x.speed = U, x.mode = m;
                        rec.rows.push_back(x);
                    }
    std::vector<std::string> warnings;
    const std::vector<cplx> loads =
        simulate_wave_loads(with_depth(config, grid.depth), rec, warnings);
    std::map<int, std::pair<double, size_t>> rms;
    for (size_t r = 0; r < loads.size(); ++r) {
        auto &[s, n] = rms[rec.rows[r].mode];
        s += std::norm(loads[r]), ++n;
    }
    std::mt19937_64 rng(seed);
    for (size_t r = 0; r < loads.size(); ++r) {
        const auto &[s, n] = rms[rec.rows[r].mode];
        const double sd = noise * std::sqrt(s / static_cast<double>(n));
        const double re = normal_deviate(rng), im = normal_deviate(rng);
        rec.rows[r].load = loads[r] + sd * cplx(re, im);
    }
    return rec;
}

void write_wave_table(const WaveRecord &rec, const std::string &path,
                      const std::vector<std::string> &comment) {
    std::ofstream out(path);
    if (!out) throw Error(ENV_ERROR, path + ": cannot write");
    for (const auto &c : comment) out << "# " << c << "\n";
    // The stated uncertainty is written when every row has one.
    bool stated = !rec.rows.empty();
    for (const auto &m : rec.rows) stated = stated && std::isfinite(m.load_std);
    out << "omega_rad_s,wave_amplitude_m,heading_deg,water_depth_m,submergence_m,speed_m_s,mode,"
           "amplitude,phase_deg"
        << (stated ? ",amplitude_std\n" : "\n");
    out.precision(17);
    for (const auto &m : rec.rows) {
        out << m.omega << "," << m.wave_amplitude << "," << m.heading / kDeg << ",";
        if (std::isfinite(m.depth))
            out << m.depth;
        else
            out << "inf";
        out << "," << m.submergence << "," << m.speed << "," << kWaveModes[m.mode] << ","
            << std::abs(m.load) << "," << std::arg(m.load) / kDeg;
        if (stated) out << "," << m.load_std;
        out << "\n";
    }
    output::close_checked(out, path);
}

} // namespace undertow::diagnose
