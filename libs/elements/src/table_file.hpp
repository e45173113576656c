#pragma once
// Reads a numeric CSV table of two columns (t, value) for the table speed
// schedule and the tabulated force: an optional header row, '#' comments and
// blank lines skipped, commas or whitespace between fields. Errors name the
// file and the line.

#include <filesystem>
#include <string>
#include <vector>

namespace rub::detail {

struct TwoColumnTable {
  std::vector<double> x, y;
  std::string header_x, header_y;  // empty when the file has no header row
};

// Throws InputError "file:line: what". Requires at least `min_rows` rows and a
// strictly increasing first column.
TwoColumnTable read_two_column_table(const std::filesystem::path& path, size_t min_rows = 2);

}  // namespace rub::detail
