// The CSV tables undertow diagnose reads: `# key: value` condition lines
// before a header row, then rows of cells. Every column is a quantity with
// the one unit the tool knows for it (`omega_rad_s`: quantity omega, unit
// rad_s); every problem is an undertow::Error naming the file, and the row
// and column where there is one.
#pragma once

#include <istream>
#include <map>
#include <string>
#include <vector>

namespace undertow::diagnose {

struct CsvColumn {
    std::string quantity, unit; // the header is quantity_unit, or quantity when unit is empty
    bool required = true;
};

class CsvTable {
  public:
    // expected: how the header should look, for the messages.
    CsvTable(const std::string &file, std::istream &in, const std::vector<CsvColumn> &schema,
             const std::string &expected);

    size_t size() const { return cells_.size(); }
    bool has(const std::string &quantity) const { return column_.count(quantity) != 0; }
    // A finite number, or an error naming the row and column.
    double number(size_t row, const std::string &quantity) const;
    const std::string &text(size_t row, const std::string &quantity) const;
    size_t line(size_t row) const { return line_[row]; } // 1-based line in the file
    [[noreturn]] void fail(size_t row, const std::string &quantity, const std::string &what) const;
    [[noreturn]] void fail(const std::string &what) const;

    const std::string &file() const { return file_; }
    // `# key: value` lines before the header, with their line numbers.
    const std::map<std::string, std::pair<std::string, size_t>> &conditions() const {
        return conditions_;
    }

  private:
    std::string file_;
    std::vector<std::string> header_;
    std::map<std::string, size_t> column_;
    std::vector<std::vector<std::string>> cells_;
    std::vector<size_t> line_;
    std::map<std::string, std::pair<std::string, size_t>> conditions_;
    size_t header_line_ = 0;
};

// A cell as a number: the whole cell, finite. False otherwise.
bool parse_number(const std::string &cell, double &value);

} // namespace undertow::diagnose
