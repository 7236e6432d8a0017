// Numeric CSV reading with located errors.
#include "missions/csv_table.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "missions/input_error.h"
#include "missions/input_file.h"

namespace simauv {

namespace {

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    cells.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

}  // namespace

int CsvTable::Find(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

int CsvTable::Require(const std::string& name) const {
  const int i = Find(name);
  if (i < 0) {
    std::string have;
    for (const auto& c : columns) have += (have.empty() ? "" : ", ") + c;
    throw InputError(file, 1, "", "column '" + name + "' is missing",
        "a header with '" + name + "' (have: " + have + ")");
  }
  return i;
}

CsvTable ReadCsvTable(const std::filesystem::path& path) {
  CsvTable t;
  t.file = path.string();
  std::ifstream in = OpenInputFile(path, "a readable CSV file");
  std::string line;
  int line_no = 0;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#')
      continue;
    std::vector<std::string> cells = SplitCells(line);
    if (!have_header) {
      for (std::size_t i = 0; i < cells.size(); ++i) {
        if (cells[i].empty())
          throw InputError(t.file, line_no, "", "empty column name in column " + std::to_string(i + 1),
              "a named column");
        for (std::size_t j = 0; j < i; ++j)
          if (cells[j] == cells[i])
            throw InputError(
                t.file, line_no, "", "column '" + cells[i] + "' appears twice", "unique column names");
      }
      t.columns = cells;
      t.header_line = line_no;
      have_header = true;
      continue;
    }
    if (cells.size() != t.columns.size())
      throw InputError(t.file, line_no, "", "row has " + std::to_string(cells.size()) + " cells",
          std::to_string(t.columns.size()) + " cells, one per column of the header");
    std::vector<double> row(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
      std::size_t used = 0;
      double v = 0;
      try {
        v = std::stod(cells[i], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != cells[i].size() || cells[i].empty() || !std::isfinite(v))
        throw InputError(t.file, line_no, t.columns[i], "'" + cells[i] + "'",
            "a finite number in column '" + t.columns[i] + "'");
      row[i] = v;
    }
    t.rows.push_back(std::move(row));
    t.row_line.push_back(line_no);
  }
  if (!have_header) throw InputError(t.file, 0, "", "the file is empty", "a header row and data rows");
  if (t.rows.empty()) throw InputError(t.file, line_no, "", "no data rows", "at least one data row");
  return t;
}

}  // namespace simauv
