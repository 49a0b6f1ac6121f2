#include "current_record.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "csv_table.hpp"
#include "station_series.hpp"
#include "undertow/sdk/plugin.hpp"

namespace undertow::diagnose {

namespace {

[[noreturn]] void fail(const std::string &file, const std::string &what) {
    throw Error(ENV_ERROR, file + ": " + what);
}

CurrentRecord read_csv(const std::string &path, std::istream &in) {
    const CsvTable table(path, in,
                         {{"t", "s"},
                          {"x", "m"},
                          {"y", "m"},
                          {"z", "m"},
                          {"u", "m_s"},
                          {"v", "m_s"},
                          {"w", "m_s", false}},
                         "t_s,x_m,y_m,z_m,u_m_s,v_m_s[,w_m_s]");
    CurrentRecord r;
    r.file = path;
    std::vector<double> *dst[6] = {&r.t, &r.x, &r.y, &r.z, &r.u, &r.v};
    const char *names[6] = {"t", "x", "y", "z", "u", "v"};
    for (size_t i = 0; i < table.size(); ++i) {
        for (int k = 0; k < 6; ++k) dst[k]->push_back(table.number(i, names[k]));
        if (table.has("w")) table.number(i, "w"); // read, so that a bad cell is an error
        if (r.t.size() > 1 && !(r.t.back() > r.t[r.t.size() - 2]))
            table.fail(i, "t", "times must increase");
    }
    return r;
}

} // namespace

CurrentRecord read_current_record(const std::string &path) {
    std::ifstream in(path);
    if (!in) fail(path, "cannot read the file");
    const int first = in.peek();
    if (first == '{') {
        const currents::StationRecord s = currents::read_noaa_station_json(path);
        CurrentRecord r;
        r.file = path;
        r.epoch_unix_s = s.unix_s.front();
        r.has_epoch = true;
        r.lat_deg = s.lat_deg;
        r.has_latitude = true;
        for (size_t i = 0; i < s.unix_s.size(); ++i) {
            r.t.push_back(s.unix_s[i] - r.epoch_unix_s);
            r.x.push_back(0), r.y.push_back(0), r.z.push_back(0);
            r.u.push_back(s.east_m_s[i]), r.v.push_back(s.north_m_s[i]);
        }
        return r;
    }
    return read_csv(path, in);
}

} // namespace undertow::diagnose
