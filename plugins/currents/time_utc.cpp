#include "undertow/currents/time_utc.hpp"

#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace undertow::currents {

namespace {

std::string trim(const std::string &s) {
    size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

} // namespace

std::optional<double> parse_iso8601_utc(const std::string &raw) {
    const std::string s = trim(raw);
    int y = 0, mo = 0, d = 0, h = 0, mi = 0, n = 0;
    double sec = 0.0;
    if (std::sscanf(s.c_str(), "%d-%d-%d%n", &y, &mo, &d, &n) != 3) return std::nullopt;
    size_t pos = static_cast<size_t>(n);
    if (pos < s.size() && (s[pos] == 'T' || s[pos] == ' ')) {
        int m2 = 0;
        if (std::sscanf(s.c_str() + pos + 1, "%d:%d%n", &h, &mi, &m2) != 2) return std::nullopt;
        pos += 1 + static_cast<size_t>(m2);
        if (pos < s.size() && s[pos] == ':') {
            char *end = nullptr;
            sec = std::strtod(s.c_str() + pos + 1, &end);
            pos = static_cast<size_t>(end - s.c_str());
        }
    }
    double offset_s = 0.0;
    if (pos < s.size()) {
        if (s[pos] == 'Z' || s[pos] == 'z') {
            ++pos;
        } else if (s[pos] == '+' || s[pos] == '-') {
            int oh = 0, om = 0, m3 = 0;
            if (std::sscanf(s.c_str() + pos + 1, "%d:%d%n", &oh, &om, &m3) != 2)
                return std::nullopt;
            offset_s = (s[pos] == '+' ? 1 : -1) * (oh * 3600.0 + om * 60.0);
            pos += 1 + static_cast<size_t>(m3);
        }
    }
    if (trim(s.substr(pos)) != "") return std::nullopt;
    if (mo < 1 || mo > 12 || d < 1 || d > 31 || h < 0 || h > 24 || mi < 0 || mi > 59 || sec < 0 ||
        sec >= 61)
        return std::nullopt;
    const std::chrono::year_month_day date{std::chrono::year{y},
                                           std::chrono::month{static_cast<unsigned>(mo)},
                                           std::chrono::day{static_cast<unsigned>(d)}};
    if (!date.ok()) return std::nullopt;
    const long long days = std::chrono::sys_days{date}.time_since_epoch().count();
    return static_cast<double>(days) * 86400.0 + h * 3600.0 + mi * 60.0 + sec - offset_s;
}

std::optional<CfTimeUnit> parse_cf_time_unit(const std::string &units) {
    const size_t since = units.find(" since ");
    if (since == std::string::npos) return std::nullopt;
    std::string unit = trim(units.substr(0, since));
    for (char &c : unit) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    double per = 0.0;
    if (unit == "seconds" || unit == "second" || unit == "s" || unit == "sec" || unit == "secs")
        per = 1.0;
    else if (unit == "minutes" || unit == "minute" || unit == "min" || unit == "mins")
        per = 60.0;
    else if (unit == "hours" || unit == "hour" || unit == "h" || unit == "hr" || unit == "hrs")
        per = 3600.0;
    else if (unit == "days" || unit == "day" || unit == "d")
        per = 86400.0;
    else
        return std::nullopt;
    std::string ref = trim(units.substr(since + 7));
    // CF allows "1970-01-01 00:00:00.0 0:00" and a bare "UTC".
    if (ref.size() > 4 && ref.compare(ref.size() - 4, 4, " UTC") == 0)
        ref = ref.substr(0, ref.size() - 4);
    std::optional<double> t = parse_iso8601_utc(ref);
    if (!t) {
        const size_t sp = ref.rfind(' ');
        if (sp != std::string::npos) t = parse_iso8601_utc(ref.substr(0, sp));
    }
    if (!t) return std::nullopt;
    return CfTimeUnit{per, *t};
}

std::string format_iso8601_utc(double unix_s) {
    // Beyond 30 million years the calendar arithmetic would overflow (found by fuzz_files).
    if (!(std::fabs(unix_s) <= 1e15)) return "(time out of range)";
    const long long total = static_cast<long long>(std::floor(unix_s));
    const long long days = total >= 0 ? total / 86400 : (total - 86399) / 86400;
    const long long rem = total - days * 86400;
    const std::chrono::year_month_day date{std::chrono::sys_days{std::chrono::days{days}}};
    const long long y = static_cast<int>(date.year());
    const unsigned m = static_cast<unsigned>(date.month()), d = static_cast<unsigned>(date.day());
    char buf[96];
    std::snprintf(buf, sizeof buf, "%04lld-%02u-%02uT%02lld:%02lld:%02lldZ", y, m, d, rem / 3600,
                  (rem / 60) % 60, rem % 60);
    return buf;
}

} // namespace undertow::currents
