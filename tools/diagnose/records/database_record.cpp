#include "records/database_record.hpp"

#include "undertow/waves/hydro_database.hpp"
#include "undertow/waves/waves_config.hpp"

namespace undertow::diagnose {

bool looks_like_database(const std::string &path) {
    for (const char *tail : {".nc", ".1", ".3", ".3fk", ".3sc", ".hst"})
        if (path.ends_with(tail)) return true;
    return false;
}

DatabaseRecordSettings database_settings_of(const nlohmann::json &config) {
    const waves::WavesSetup w = waves::read_waves_config(
        Config::from_json(config.is_object() ? config : nlohmann::json::object()));
    DatabaseRecordSettings s;
    s.density = w.water.density;
    s.gravity = w.water.gravity;
    s.submergence = w.submergence;
    s.ulen = w.use_database ? w.database.ulen : 1.0;
    return s;
}

WaveRecord read_database_record(const std::string &path, const DatabaseRecordSettings &s) {
    waves::WamitSettings w;
    w.ulen = s.ulen;
    w.water.density = s.density;
    w.water.gravity = s.gravity;
    w.submergence = s.submergence;
    const waves::HydroDatabase db = waves::read_database_file(path, w);
    WaveRecord rec;
    rec.file = path;
    rec.computed = true;
    const size_t nb = db.heading.size();
    for (size_t i = 0; i < db.omega.size(); ++i)
        for (size_t b = 0; b < nb; ++b)
            for (int j = 0; j < 6; ++j) {
                WaveMeasurement m;
                m.omega = db.omega[i];
                m.wave_amplitude = s.wave_amplitude;
                m.heading = db.heading[b];
                m.depth = db.water.depth;
                m.submergence = db.submergence;
                m.speed = 0;
                m.mode = j;
                m.load = s.wave_amplitude * db.excitation[i * nb + b][j];
                // A BEM solution states no uncertainty: the noise is
                // estimated from the table as for any other.
                m.line = rec.rows.size() + 1;
                rec.rows.push_back(m);
            }
    return rec;
}

} // namespace undertow::diagnose
