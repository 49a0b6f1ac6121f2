#include "current_record.hpp"

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "station_series.hpp"
#include "undertow/sdk/plugin.hpp"

namespace undertow::diagnose {

namespace {

[[noreturn]] void fail(const std::string &file, const std::string &what) {
    throw Error(ENV_ERROR, file + ": " + what);
}

std::vector<std::string> split(const std::string &line) {
    std::vector<std::string> out;
    std::string cell;
    std::stringstream ss(line);
    while (std::getline(ss, cell, ',')) {
        while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
        while (!cell.empty() && cell.front() == ' ') cell.erase(cell.begin());
        out.push_back(cell);
    }
    return out;
}

CurrentRecord read_csv(const std::string &path, std::istream &in) {
    CurrentRecord r;
    r.file = path;
    std::string line;
    size_t row = 0;
    while (std::getline(in, line)) {
        ++row;
        if (!line.empty() && line[0] != '#') break;
    }
    const std::vector<std::string> header = split(line);
    // Each quantity has one unit the tool knows; a known quantity in
    // another unit is named as such, not as a missing column.
    const std::map<std::string, std::string> units = {
        {"t", "s"}, {"x", "m"}, {"y", "m"}, {"z", "m"}, {"u", "m_s"}, {"v", "m_s"}, {"w", "m_s"}};
    std::map<std::string, size_t> col;
    for (size_t c = 0; c < header.size(); ++c) {
        const std::string &h = header[c];
        const size_t us = h.find('_');
        const std::string q = h.substr(0, us),
                          unit = us == std::string::npos ? "" : h.substr(us + 1);
        auto it = units.find(q);
        if (it == units.end())
            fail(path, "row " + std::to_string(row) + ", column " + std::to_string(c + 1) +
                           ": unknown column \"" + h +
                           "\" (expected t_s,x_m,y_m,z_m,u_m_s,v_m_s[,w_m_s])");
        if (unit != it->second)
            fail(path, "row " + std::to_string(row) + ", column " + std::to_string(c + 1) +
                           ": unit \"" + unit + "\" of " + q + " is not one the tool knows (use " +
                           q + "_" + it->second + ")");
        col[q] = c;
    }
    for (const char *need : {"t", "x", "y", "z", "u", "v"})
        if (!col.count(need))
            fail(path, "row " + std::to_string(row) + ": missing column " + std::string(need) +
                           "_" + units.at(need));
    std::vector<double> *dst[6] = {&r.t, &r.x, &r.y, &r.z, &r.u, &r.v};
    const char *names[6] = {"t", "x", "y", "z", "u", "v"};
    while (std::getline(in, line)) {
        ++row;
        if (line.empty() || line[0] == '#') continue;
        const std::vector<std::string> cells = split(line);
        if (cells.size() != header.size())
            fail(path, "row " + std::to_string(row) + ": " + std::to_string(cells.size()) +
                           " cells, the header has " + std::to_string(header.size()));
        for (int k = 0; k < 6; ++k) {
            const size_t c = col[names[k]];
            char *end = nullptr;
            const double v = std::strtod(cells[c].c_str(), &end);
            if (cells[c].empty() || *end)
                fail(path, "row " + std::to_string(row) + ", column " + std::to_string(c + 1) +
                               ": \"" + cells[c] + "\" is not a number");
            if (!std::isfinite(v))
                fail(path, "row " + std::to_string(row) + ", column " + std::to_string(c + 1) +
                               ": " + header[c] + " is not finite");
            dst[k]->push_back(v);
        }
        if (r.t.size() > 1 && !(r.t.back() > r.t[r.t.size() - 2]))
            fail(path, "row " + std::to_string(row) + ", column " + std::to_string(col["t"] + 1) +
                           ": times must increase");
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
