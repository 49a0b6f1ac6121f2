#include "csv_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "undertow/sdk/error.hpp"
#include "undertow/sdk/regular_file.hpp"

namespace undertow::currents {

namespace {

std::vector<std::string> split(const std::string &line) {
    std::vector<std::string> out;
    std::string cell;
    std::stringstream ss(line);
    while (std::getline(ss, cell, ',')) {
        size_t a = cell.find_first_not_of(" \t\r\""), b = cell.find_last_not_of(" \t\r\"");
        out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    if (!line.empty() && line.back() == ',') out.push_back("");
    return out;
}

int column(const std::vector<std::string> &header, const std::string &forced,
           std::initializer_list<const char *> usual) {
    for (size_t i = 0; i < header.size(); ++i) {
        if (!forced.empty() && header[i] == forced) return static_cast<int>(i);
        if (forced.empty())
            for (const char *u : usual)
                if (header[i] == u) return static_cast<int>(i);
    }
    return -1;
}

std::vector<double> unique_sorted(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
}

size_t index_of(const std::vector<double> &axis, double x) {
    return static_cast<size_t>(std::lower_bound(axis.begin(), axis.end(), x) - axis.begin());
}

} // namespace

CsvGridReader::CsvGridReader(const std::string &path, const CsvColumns &c, double time_offset_s) {
    auto fail = [&](const std::string &what) {
        return Error(ENV_ERROR, "CSV file '" + path + "': " + what);
    };
    require_regular_file(path, "CSV file");
    std::ifstream in(path);
    if (!in) throw fail("cannot open");
    std::string line;
    size_t line_no = 0;
    std::vector<std::string> header;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty() || line[0] == '#') continue;
        // A spreadsheet's UTF-8 byte-order mark would hide the first
        // column's name (the time column, usually).
        if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);
        header = split(line);
        break;
    }
    if (header.empty()) throw fail("no header row");
    const std::pair<const char *, const std::string *> named[] = {
        {"time", &c.time}, {"x", &c.x}, {"y", &c.y}, {"z", &c.z},
        {"u", &c.u},       {"v", &c.v}, {"w", &c.w}};
    for (const auto &[key, name] : named)
        if (!name->empty() && column(header, *name, {}) < 0)
            throw fail("no column named '" + *name + "' (set in variables." + key +
                       "; header: " + line.substr(0, 200) + ")");
    const int ct = column(header, c.time, {"timestamp", "time", "t", "t_s"});
    const int cx = column(header, c.x, {"x", "x_m"});
    const int cy = column(header, c.y, {"y", "y_m"});
    const int cz = column(header, c.z, {"z", "z_m"});
    const int cu = column(header, c.u, {"flow_x", "vx", "u", "u_m_s", "current_x"});
    const int cv = column(header, c.v, {"flow_y", "vy", "v", "v_m_s", "current_y"});
    const int cw = column(header, c.w, {"flow_z", "vz", "w", "w_m_s", "current_z"});
    if (cx < 0 || cy < 0) throw fail("no x or y column (header: " + line + ")");
    if (cu < 0 || cv < 0)
        throw fail("no velocity columns (looked for flow_x/vx/u and flow_y/vy/v)");
    struct Row {
        double t, x, y, z, u, v, w;
        size_t line;
    };
    std::vector<Row> rows;
    const size_t kMaxRows = 20000000;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos)
            continue;
        const std::vector<std::string> cells = split(line);
        auto get = [&](int col, double fallback) {
            if (col < 0) return fallback;
            if (static_cast<size_t>(col) >= cells.size())
                throw fail("line " + std::to_string(line_no) + " has " +
                           std::to_string(cells.size()) + " cells, fewer than the header");
            char *end = nullptr;
            const double x = std::strtod(cells[static_cast<size_t>(col)].c_str(), &end);
            if (end == cells[static_cast<size_t>(col)].c_str() || *end || !std::isfinite(x))
                throw fail("line " + std::to_string(line_no) + ", column '" +
                           header[static_cast<size_t>(col)] + "': \"" +
                           cells[static_cast<size_t>(col)] + "\" is not a finite number");
            return x;
        };
        rows.push_back({get(ct, 0.0), get(cx, 0.0), get(cy, 0.0), get(cz, 0.0), get(cu, 0.0),
                        get(cv, 0.0), get(cw, 0.0), line_no});
        if (rows.size() > kMaxRows) throw fail("more than 2e7 rows");
    }
    if (rows.empty()) throw fail("no data rows");
    std::vector<double> ts, xs, ys, zs;
    for (const Row &r : rows)
        ts.push_back(r.t), xs.push_back(r.x), ys.push_back(r.y), zs.push_back(r.z);
    axes_.x_m = unique_sorted(xs);
    axes_.y_m = unique_sorted(ys);
    std::vector<double> z = unique_sorted(zs);
    const std::vector<double> t = unique_sorted(ts);
    // Depth positive down, ascending.
    for (auto it = z.rbegin(); it != z.rend(); ++it) axes_.depth_m.push_back(-*it);
    const size_t nx = axes_.x_m.size(), ny = axes_.y_m.size(), nz = axes_.depth_m.size(),
                 nt = t.size();
    if (nx * ny * nz * nt > 4 * rows.size() + 64)
        throw fail("the rows do not form a lattice: " + std::to_string(nx) + " x " +
                   std::to_string(ny) + " x " + std::to_string(nz) + " x " + std::to_string(nt) +
                   " nodes for " + std::to_string(rows.size()) + " rows");
    const float nan = std::numeric_limits<float>::quiet_NaN();
    slices_.assign(
        nt, GridSlice{std::vector<float>(nx * ny * nz, nan), std::vector<float>(nx * ny * nz, nan),
                      cw >= 0 ? std::vector<float>(nx * ny * nz, nan) : std::vector<float>()});
    // A node given twice is an error, not the last row winning: without a
    // time column, a series of a station becomes one node given many times.
    std::vector<size_t> line_of(nt * nx * ny * nz, 0);
    for (const Row &r : rows) {
        const size_t it = index_of(t, r.t), ix = index_of(axes_.x_m, r.x),
                     iy = index_of(axes_.y_m, r.y);
        const size_t iz = nz - 1 - index_of(z, r.z);
        const size_t k = (iz * ny + iy) * nx + ix;
        size_t &first = line_of[it * nx * ny * nz + k];
        if (first)
            throw fail(
                "lines " + std::to_string(first) + " and " + std::to_string(r.line) +
                " give the same node (t, x, y, z)" +
                (ct < 0 ? "; there is no time column (looked for timestamp, time, t, t_s)" : ""));
        first = r.line;
        slices_[it].u[k] = stored_velocity(r.u);
        slices_[it].v[k] = stored_velocity(r.v);
        if (cw >= 0) slices_[it].w[k] = stored_velocity(r.w);
    }
    if (nz == 1) axes_.depth_m.clear();
    for (double x : t) axes_.time_s.push_back(x - time_offset_s);
    description_ = "CSV '" + path + "': " + std::to_string(nx) + " x " + std::to_string(ny) +
                   " x " + std::to_string(nz) + " nodes, " + std::to_string(nt) + " times, " +
                   std::to_string(rows.size()) + " rows";
}

} // namespace undertow::currents
