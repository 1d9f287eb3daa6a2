#pragma once
// Numeric CSV tables: the data files of data/ (provenance lines starting with '#', a header row
// naming each column with its unit, numeric rows; a WebPlotDigitizer export without a header is
// accepted too) and the curves each scene writes.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace wp::validation {

struct Column {
  std::string name;  // with its unit, e.g. "Ca (-)" or "u_crit (m/s)"
  std::vector<double> values;
};

struct Table {
  std::vector<std::string> provenance;  // the '#' lines, without the '#'
  std::vector<Column> columns;
  const Column& column(std::string_view name) const;  // throws InputError if absent
  std::size_t rows() const { return columns.empty() ? 0 : columns.front().values.size(); }
};

// Parses CSV text; `source` names the file in error messages. Throws core::DataFileError on a
// broken header (empty or repeated names), ragged rows, or a cell that is not a number.
Table parse_csv(std::string_view text, const std::string& source);
Table read_csv(const std::filesystem::path& path);

// Writes the columns (all of one length) with a header row; atomic (temp file, then rename).
void write_csv(const std::filesystem::path& path, const std::vector<Column>& columns);

}  // namespace wp::validation
