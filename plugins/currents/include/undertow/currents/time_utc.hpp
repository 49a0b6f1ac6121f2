// UTC instants as seconds since 1970-01-01T00:00:00Z, from ISO 8601 text
// and from CF "units since reference" time axes. Leap seconds are ignored,
// as CF's standard calendar does.
#pragma once

#include <optional>
#include <string>

namespace undertow::currents {

// "2024-10-28", "2024-10-28T03:00:00Z", "2024-10-28 03:00:00", with an
// optional fraction and "Z" or "+hh:mm"; nullopt when it is not one.
std::optional<double> parse_iso8601_utc(const std::string &text);

// A CF time unit such as "days since 2000-12-31 00:00:00": seconds per unit
// and the reference instant. nullopt when it is not one.
struct CfTimeUnit {
    double seconds_per_unit;
    double reference_unix_s;
};
std::optional<CfTimeUnit> parse_cf_time_unit(const std::string &units);

std::string format_iso8601_utc(double unix_s);

} // namespace undertow::currents
