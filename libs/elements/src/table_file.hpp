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
  std::vector<long> lines;         // the file line of each row
  std::string header_x, header_y;  // empty when the file has no header row
};

// The fields of a CSV line: separated by commas, semicolons or whitespace.
std::vector<std::string> split_fields(const std::string& line);
// A whole field as a finite-or-not double (a leading '+' allowed); false when not a number.
bool parse_double(const std::string& s, double* x);

// Throws InputError "file:line: what". Requires at least `min_rows` rows and a
// strictly increasing first column.
TwoColumnTable read_two_column_table(const std::filesystem::path& path, size_t min_rows = 2);

}  // namespace rub::detail
