#include "undertow/currents/station_series.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "undertow/currents/time_utc.hpp"
#include "undertow/sdk/error.hpp"
#include "undertow/sdk/regular_file.hpp"

namespace undertow::currents {

StationRecord read_noaa_station_json(const std::string &path) {
    auto fail = [&](const std::string &what) {
        return Error(ENV_ERROR, "station file '" + path + "': " + what);
    };
    const std::string text = read_regular_file(path, "station file");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception &e) {
        throw fail(std::string("not valid JSON: ") + e.what());
    }
    if (!j.is_object() || !j.contains("s") || !j.contains("d") || !j["s"].is_object() ||
        !j["d"].is_object())
        throw fail(
            "expected an object with \"s\" (speed, cm/s) and \"d\" (direction towards, deg) maps");
    StationRecord r;
    if (j.contains("metadata") && j["metadata"].is_object()) {
        const auto &m = j["metadata"];
        auto str = [&](const char *k) {
            return m.contains(k) && m[k].is_string() ? m[k].get<std::string>() : std::string();
        };
        r.id = str("id");
        r.name = str("name");
        // NOAA writes the coordinates as text ("47.7"): read whole, in range,
        // or refused (atof took "north" for 0).
        auto degrees = [&](const char *k, double limit) {
            if (!m.contains(k)) return 0.0;
            const std::string value = m[k].is_number() ? m[k].dump() : str(k);
            char *end = nullptr;
            const double v = std::strtod(value.c_str(), &end);
            if (value.empty() || *end || !std::isfinite(v) || std::fabs(v) > limit)
                throw fail(std::string("metadata ") + k + " \"" + value.substr(0, 40) +
                           "\" is not a number of degrees within +-" +
                           std::to_string(static_cast<int>(limit)));
            return v;
        };
        r.lat_deg = degrees("lat", 90);
        r.lon_deg = degrees("lon", 360);
    }
    std::map<double, std::pair<double, double>> samples;
    std::map<double, std::string> key_of; // a time written twice ("K" and "K.0") is an error
    for (auto it = j["s"].begin(); it != j["s"].end(); ++it) {
        char *end = nullptr;
        const double ms = std::strtod(it.key().c_str(), &end);
        if (end == it.key().c_str() || *end || !std::isfinite(ms))
            throw fail("time key \"" + it.key() + "\" is not a number of milliseconds");
        if (!it->is_number()) throw fail("speed at " + it.key() + " is not a number");
        auto d = j["d"].find(it.key());
        if (d == j["d"].end() || !d->is_number()) {
            ++r.skipped;
            continue;
        }
        const double s = it->get<double>(), dir = d->get<double>();
        if (!std::isfinite(s) || !std::isfinite(dir) || s < 0 || s > 1000)
            throw fail("sample at " + it.key() + " is out of range");
        const auto [first, fresh] = key_of.try_emplace(ms / 1000.0, it.key());
        if (!fresh)
            throw fail("time keys \"" + first->second + "\" and \"" + it.key() +
                       "\" are the same time: a series holds each time once");
        samples[ms / 1000.0] = {s, dir};
    }
    if (samples.size() < 2) throw fail("fewer than two complete samples");
    for (const auto &[t, sd] : samples) {
        // Direction is where the water flows towards, clockwise from true north.
        const double rad = sd.second * M_PI / 180.0;
        r.unix_s.push_back(t);
        r.east_m_s.push_back(0.01 * sd.first * std::sin(rad));
        r.north_m_s.push_back(0.01 * sd.first * std::cos(rad));
    }
    return r;
}

StationCurrent::StationCurrent(StationRecord r, StationOptions o) : r_(std::move(r)), o_(o) {
    for (double u : r_.unix_s) t_.push_back(u - o_.epoch_unix_s);
}

void StationCurrent::eval(double t, std::span<const double> xyz, std::span<double> uvw,
                          std::span<uint8_t> valid) const {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    double u = nan, v = nan;
    bool ok = true;
    double tt = t;
    if (t < t_.front() || t > t_.back()) {
        ok = o_.clamp_outside;
        tt = std::clamp(t, t_.front(), t_.back());
    }
    if (ok) {
        size_t i = static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), tt) - t_.begin());
        i = std::clamp<size_t>(i, 1, t_.size() - 1);
        const double dt = t_[i] - t_[i - 1];
        if (dt > o_.max_gap_s && tt != t_[i] && tt != t_[i - 1]) {
            ok = false;
        } else {
            const double w = (tt - t_[i - 1]) / dt;
            u = (1 - w) * r_.east_m_s[i - 1] + w * r_.east_m_s[i];
            v = (1 - w) * r_.north_m_s[i - 1] + w * r_.north_m_s[i];
        }
    }
    for (size_t q = 0; q < xyz.size() / 3; ++q) {
        const double f = o_.profile.factor(-xyz[3 * q + 2]);
        valid[q] = ok && f >= 0;
        uvw[3 * q] = valid[q] ? f * u : nan;
        uvw[3 * q + 1] = valid[q] ? f * v : nan;
        uvw[3 * q + 2] = valid[q] ? 0.0 : nan;
    }
}

std::string StationCurrent::describe() const {
    return "station " + r_.id + " \"" + r_.name + "\": " + std::to_string(r_.unix_s.size()) +
           " samples from " + format_iso8601_utc(r_.unix_s.front()) + " to " +
           format_iso8601_utc(r_.unix_s.back()) +
           (r_.skipped ? ", " + std::to_string(r_.skipped) + " speeds without a direction skipped"
                       : "");
}

} // namespace undertow::currents
