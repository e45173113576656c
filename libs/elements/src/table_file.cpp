#include "table_file.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>

#include "rub/model/error.hpp"
#include "rub/model/input_file.hpp"

namespace rub::detail {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  for (char c : line) {
    if (c == ',' || c == ';' || std::isspace(static_cast<unsigned char>(c))) {
      if (!field.empty()) out.push_back(field);
      field.clear();
    } else {
      field += c;
    }
  }
  if (!field.empty()) out.push_back(field);
  return out;
}

bool parse_double(const std::string& s, double* x) {
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (begin != end && *begin == '+') ++begin;
  auto [ptr, ec] = std::from_chars(begin, end, *x);
  return ec == std::errc() && ptr == end;
}

TwoColumnTable read_two_column_table(const std::filesystem::path& path, size_t min_rows) {
  const std::string file = path.string();
  if (!std::filesystem::exists(path)) throw input_error(file, 0, "cannot open the table file");
  check_input_file(path, kMaxTableFileBytes, "table file");
  std::ifstream in(path);
  if (!in) throw input_error(file, 0, "cannot open the table file");
  TwoColumnTable table;
  std::string line;
  long line_no = 0;
  bool seen_row = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    const auto fields = split_fields(line);
    if (fields.empty()) continue;
    if (fields.size() != 2)
      throw input_error(file, line_no,
                        "expected two columns (x, value), found " + std::to_string(fields.size()));
    double x = 0.0, y = 0.0;
    const bool numeric = parse_double(fields[0], &x) && parse_double(fields[1], &y);
    if (!numeric) {
      if (!seen_row && table.header_x.empty()) {
        table.header_x = fields[0];
        table.header_y = fields[1];
        continue;
      }
      throw input_error(file, line_no, "expected two numbers, found '" + line + "'");
    }
    if (!std::isfinite(x) || !std::isfinite(y))
      throw input_error(file, line_no, "values must be finite");
    if (seen_row && !(x > table.x.back()))
      throw input_error(file, line_no, "the first column must increase strictly");
    table.x.push_back(x);
    table.y.push_back(y);
    table.lines.push_back(line_no);
    seen_row = true;
  }
  if (table.x.size() < min_rows)
    throw input_error(file, line_no,
                      "the table needs at least " + std::to_string(min_rows) + " rows");
  return table;
}

}  // namespace rub::detail
