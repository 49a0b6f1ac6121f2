#include "records/csv_table.hpp"

#include "records/record_limits.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "undertow/sdk/error.hpp"

namespace undertow::diagnose {

namespace {

std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
    size_t b = 0;
    while (b < s.size() && (s[b] == ' ' || s[b] == '\t')) ++b;
    return s.substr(b);
}

std::vector<std::string> split(const std::string &line) {
    std::vector<std::string> out;
    std::string cell;
    std::stringstream ss(line);
    while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
    if (!line.empty() && line.back() == ',') out.emplace_back();
    return out;
}

} // namespace

bool parse_number(const std::string &cell, double &value) {
    if (cell.empty()) return false;
    char *end = nullptr;
    value = std::strtod(cell.c_str(), &end);
    return *end == '\0';
}

CsvTable::CsvTable(const std::string &file, std::istream &in, const std::vector<CsvColumn> &schema,
                   const std::string &expected)
    : file_(file) {
    std::string line;
    size_t n = 0;
    bool found = false;
    while (std::getline(in, line)) {
        ++n;
        const std::string t = trim(line);
        if (t.empty()) continue;
        if (t[0] == '#') {
            const std::string body = trim(t.substr(1));
            const size_t colon = body.find(':');
            if (colon != std::string::npos && colon > 0)
                conditions_[trim(body.substr(0, colon))] = {trim(body.substr(colon + 1)), n};
            continue;
        }
        found = true;
        break;
    }
    if (!found) fail("no header row (expected " + expected + ")");
    header_line_ = n;
    header_ = split(line);
    for (size_t c = 0; c < header_.size(); ++c) {
        const std::string &h = header_[c];
        // The longest quantity the header starts with: wave_amplitude_m is
        // wave_amplitude in m, not amplitude.
        const CsvColumn *match = nullptr;
        for (const CsvColumn &s : schema) {
            const bool exact = s.unit.empty() ? h == s.quantity : h == s.quantity + "_" + s.unit;
            const bool prefix = h == s.quantity || h.rfind(s.quantity + "_", 0) == 0;
            if ((exact || prefix) && (!match || s.quantity.size() > match->quantity.size()))
                match = &s;
        }
        const std::string where =
            "row " + std::to_string(n) + ", column " + std::to_string(c + 1) + ": ";
        if (!match) fail(where + "unknown column \"" + h + "\" (expected " + expected + ")");
        const std::string want =
            match->unit.empty() ? match->quantity : match->quantity + "_" + match->unit;
        if (h != want) {
            const std::string unit =
                h.size() > match->quantity.size() ? h.substr(match->quantity.size() + 1) : "";
            fail(where + "unit \"" + unit + "\" of " + match->quantity +
                 " is not one the tool knows (use " + want + ")");
        }
        if (column_.count(match->quantity)) fail(where + "column " + h + " appears twice");
        column_[match->quantity] = c;
    }
    for (const CsvColumn &s : schema)
        if (s.required && !column_.count(s.quantity))
            fail("row " + std::to_string(n) + ": missing column " +
                 (s.unit.empty() ? s.quantity : s.quantity + "_" + s.unit) + " (expected " +
                 expected + ")");
    while (std::getline(in, line)) {
        ++n;
        const std::string t = trim(line);
        if (t.empty() || t[0] == '#') continue;
        std::vector<std::string> cells = split(t);
        if (cells.size() != header_.size())
            fail("row " + std::to_string(n) + ": " + std::to_string(cells.size()) +
                 " cells, the header has " + std::to_string(header_.size()));
        if (cells_.size() == kRecordRowsMax)
            fail("more than " + std::to_string(kRecordRowsMax) +
                 " rows, the most diagnose reads (docs/hardening.md)");
        cells_.push_back(std::move(cells));
        line_.push_back(n);
    }
}

double CsvTable::number(size_t row, const std::string &q) const {
    const std::string &cell = cells_[row][column_.at(q)];
    double v = 0;
    if (!parse_number(cell, v)) fail(row, q, "\"" + cell + "\" is not a number");
    if (!std::isfinite(v)) fail(row, q, header_[column_.at(q)] + " is not finite");
    return v;
}

const std::string &CsvTable::text(size_t row, const std::string &q) const {
    return cells_[row][column_.at(q)];
}

void CsvTable::fail(size_t row, const std::string &q, const std::string &what) const {
    fail("row " + std::to_string(line_[row]) + ", column " + std::to_string(column_.at(q) + 1) +
         ": " + what);
}

void CsvTable::fail(const std::string &what) const { throw Error(ENV_ERROR, file_ + ": " + what); }

} // namespace undertow::diagnose
