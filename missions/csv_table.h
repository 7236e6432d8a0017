// A numeric CSV table with unit-carrying headers, read with errors that name file, line, column.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace simauv {

/// Columns of numbers under a header row; '#' lines are comments.  Every cell must parse as
/// a finite number; every row must have as many cells as the header.
struct CsvTable {
  std::string file;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<int> row_line;  ///< 1-based file line of each row
  int header_line = 1;        ///< 1-based file line of the header

  /// Index of a column, or -1.
  int Find(const std::string& name) const;
  /// Index of a column; throws InputError naming the file and the missing column.
  int Require(const std::string& name) const;
};

/// Reads `path`.  Throws InputError for a missing file, an empty table, a duplicate column,
/// a short or long row, or a cell that is not a finite number (naming line and column).
CsvTable ReadCsvTable(const std::filesystem::path& path);

}  // namespace simauv
