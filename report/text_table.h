// A CSV table of text cells with a header row, for run outputs that mix numbers and labels.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace simauv::report {

/// Rows of cells under a header; '#' lines are comments; cells may be double-quoted
/// ("a, b" and "" for a quote), as cli writes labels.
struct TextTable {
  std::string file;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> row_line;  ///< 1-based file line of each row

  /// Index of a column, or -1.
  int Find(const std::string& name) const;
  /// Index of a column; throws InputError naming the file and the column.
  int Require(const std::string& name) const;
  /// The number in a cell; NaN when the cell is empty or not a number (or col < 0).
  double Number(std::size_t row, int col) const;
  /// The text of a cell ("" when col < 0).
  const std::string& Text(std::size_t row, int col) const;
};

/// Reads `path`.  Throws InputError for a missing file, no header, a duplicate column or a
/// row with a different number of cells (naming its line).
TextTable ReadTextTable(const std::filesystem::path& path);

}  // namespace simauv::report
