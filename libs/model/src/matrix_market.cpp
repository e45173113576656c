// Matrix Market reader: coordinate and array formats, real or integer fields,
// general or symmetric (one triangle stored, the other filled in here).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "rub/model/error.hpp"
#include "rub/model/input_file.hpp"
#include "rub/model/readers.hpp"
#include "text_input.hpp"

namespace rub {
namespace {

using detail::quote_token;

// Largest dimension accepted (Eigen's sparse index is int) and largest dense
// array (values), so that a mangled size line cannot ask for absurd memory.
constexpr long long kMaxDimension = kMaxMatrixDimension;
constexpr long long kMaxArrayValues = 200'000'000;

struct Entry {
  Index row = 0;
  Index col = 0;
  double value = 0.0;
  long line = 0;
};

constexpr const char* kBannerForm =
    "expected the banner '%%MatrixMarket matrix coordinate|array real|integer general|symmetric'";

bool is_skippable(std::string_view line) {
  const std::string_view t = detail::trim(line);
  return t.empty() || t.front() == '%';
}

class MatrixMarketReader {
 public:
  explicit MatrixMarketReader(const std::filesystem::path& path)
      : file_(path.string()), lines_(detail::read_lines(path, &unterminated_)) {}

  SparseMatrix read() {
    if (unterminated_ && !is_skippable(lines_.back()))
      detail::fail_unterminated(file_, lines_.size());
    read_banner();
    read_size();
    std::vector<Entry> entries = coordinate_ ? read_coordinate() : read_array();
    return assemble(std::move(entries));
  }

 private:
  [[noreturn]] void fail(long line, const std::string& what) const {
    throw input_error(file_, line, what);
  }

  void read_banner() {
    if (lines_.empty()) fail(1, "the file is empty: " + std::string(kBannerForm));
    const auto tokens = detail::split_whitespace(lines_[0]);
    if (tokens.empty() || !detail::iequals(tokens[0], "%%MatrixMarket"))
      fail(1, std::string(kBannerForm));
    if (tokens.size() != 5)
      fail(1, "the banner has " + std::to_string(tokens.size()) + " words: " + kBannerForm);
    if (!detail::iequals(tokens[1], "matrix"))
      fail(1, "object " + quote_token(tokens[1]) + ": expected 'matrix'");
    if (detail::iequals(tokens[2], "coordinate"))
      coordinate_ = true;
    else if (detail::iequals(tokens[2], "array"))
      coordinate_ = false;
    else
      fail(1, "format " + quote_token(tokens[2]) + ": expected 'coordinate' or 'array'");
    if (detail::iequals(tokens[3], "real") || detail::iequals(tokens[3], "double"))
      integer_ = false;
    else if (detail::iequals(tokens[3], "integer"))
      integer_ = true;
    else
      fail(1, "field " + quote_token(tokens[3]) +
                  ": expected 'real' or 'integer' (complex and pattern matrices cannot be a "
                  "mass or stiffness)");
    if (detail::iequals(tokens[4], "general"))
      symmetric_ = false;
    else if (detail::iequals(tokens[4], "symmetric"))
      symmetric_ = true;
    else
      fail(1, "symmetry " + quote_token(tokens[4]) + ": expected 'general' or 'symmetric'");
  }

  // Index of the next line that is neither blank nor a comment, or lines_.size().
  size_t next_data_line(size_t from) const {
    while (from < lines_.size() && is_skippable(lines_[from])) ++from;
    return from;
  }
  long line_number(size_t index) const { return static_cast<long>(index) + 1; }
  long end_line() const { return static_cast<long>(std::max<size_t>(lines_.size(), 1)); }

  long long size_value(std::string_view token, long line, const char* what) const {
    const auto v = detail::parse_integer(token);
    if (!v)
      fail(line, std::string(what) + " " + quote_token(token) + ": expected a positive integer");
    if (*v < 1 || *v > kMaxDimension)
      fail(line, std::string(what) + " = " + std::to_string(*v) + ": must be 1.." +
                     std::to_string(kMaxDimension));
    return *v;
  }

  void read_size() {
    cursor_ = next_data_line(1);
    const std::string expected = coordinate_ ? "'rows columns entries'" : "'rows columns'";
    if (cursor_ >= lines_.size())
      fail(end_line(), "the file ends before the size line: expected " + expected);
    const long line = line_number(cursor_);
    const auto tokens = detail::split_whitespace(lines_[cursor_]);
    if (tokens.size() != (coordinate_ ? 3u : 2u))
      fail(line,
           "size line has " + std::to_string(tokens.size()) + " numbers: expected " + expected);
    rows_ = size_value(tokens[0], line, "rows");
    cols_ = size_value(tokens[1], line, "columns");
    if (coordinate_) {
      const auto nnz = detail::parse_integer(tokens[2]);
      if (!nnz || *nnz < 0)
        fail(line, "entries " + quote_token(tokens[2]) + ": expected an integer >= 0");
      if (*nnz > rows_ * cols_)
        fail(line, "entries = " + std::to_string(*nnz) +
                       ": more than rows x columns = " + std::to_string(rows_ * cols_));
      declared_ = *nnz;
    }
    if (symmetric_ && rows_ != cols_)
      fail(line, "a symmetric matrix must be square, the size line gives " + std::to_string(rows_) +
                     " x " + std::to_string(cols_));
    if (!coordinate_) {
      declared_ = symmetric_ ? rows_ * (rows_ + 1) / 2 : rows_ * cols_;
      if (declared_ > kMaxArrayValues)
        fail(line, "an array of " + std::to_string(declared_) + " values is too large (limit " +
                       std::to_string(kMaxArrayValues) + "): use the coordinate format");
    }
    ++cursor_;
  }

  double value(std::string_view token, long line) const {
    if (integer_) {
      const auto v = detail::parse_integer(token);
      if (!v) fail(line, "value " + quote_token(token) + ": expected an integer (field 'integer')");
      return static_cast<double>(*v);
    }
    const auto v = detail::parse_real(token);
    if (!v) fail(line, "value " + quote_token(token) + ": expected a real number");
    if (!std::isfinite(*v)) fail(line, "value " + quote_token(token) + ": must be finite");
    return *v;
  }

  [[noreturn]] void too_many(long line) const {
    fail(line, "more entries than the " + std::to_string(declared_) + " declared on the size line");
  }
  [[noreturn]] void too_few(long long found) const {
    fail(end_line(), "the file ends after " + std::to_string(found) + " of the " +
                         std::to_string(declared_) + " entries declared on the size line");
  }

  std::vector<Entry> read_coordinate() {
    std::vector<Entry> entries;
    entries.reserve(static_cast<size_t>(std::min<long long>(declared_, lines_.size())));
    for (size_t i = next_data_line(cursor_); i < lines_.size(); i = next_data_line(i + 1)) {
      const long line = line_number(i);
      if (static_cast<long long>(entries.size()) == declared_) too_many(line);
      const auto tokens = detail::split_whitespace(lines_[i]);
      if (tokens.size() != 3)
        fail(line,
             "entry has " + std::to_string(tokens.size()) + " fields: expected 'row column value'");
      const auto r = detail::parse_integer(tokens[0]);
      const auto c = detail::parse_integer(tokens[1]);
      if (!r) fail(line, "row " + quote_token(tokens[0]) + ": expected an integer");
      if (!c) fail(line, "column " + quote_token(tokens[1]) + ": expected an integer");
      if (*r < 1 || *r > rows_)
        fail(line, "row index " + std::to_string(*r) + " out of range 1.." + std::to_string(rows_));
      if (*c < 1 || *c > cols_)
        fail(line,
             "column index " + std::to_string(*c) + " out of range 1.." + std::to_string(cols_));
      if (symmetric_ && *r < *c)
        fail(line, "entry (" + std::to_string(*r) + ", " + std::to_string(*c) +
                       ") is above the diagonal: a symmetric file stores the lower triangle "
                       "(row >= column)");
      entries.push_back(
          {static_cast<Index>(*r - 1), static_cast<Index>(*c - 1), value(tokens[2], line), line});
    }
    if (static_cast<long long>(entries.size()) < declared_)
      too_few(static_cast<long long>(entries.size()));
    return entries;
  }

  std::vector<Entry> read_array() {
    std::vector<Entry> entries;
    long long count = 0;
    Index row = 0;
    Index col = 0;
    for (size_t i = next_data_line(cursor_); i < lines_.size(); i = next_data_line(i + 1)) {
      const long line = line_number(i);
      if (count == declared_) too_many(line);
      const auto tokens = detail::split_whitespace(lines_[i]);
      if (tokens.size() != 1)
        fail(line, "array line has " + std::to_string(tokens.size()) +
                       " fields: expected one value per line");
      const double v = value(tokens[0], line);
      if (v != 0.0) entries.push_back({row, col, v, line});
      ++count;
      // Column-major; a symmetric array holds the lower triangle column by column.
      if (++row == rows_) {
        ++col;
        row = symmetric_ ? col : 0;
      }
    }
    if (count < declared_) too_few(count);
    return entries;
  }

  SparseMatrix assemble(std::vector<Entry> entries) const {
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      return a.col != b.col ? a.col < b.col : a.row < b.row;
    });
    for (size_t k = 1; k < entries.size(); ++k)
      if (entries[k].row == entries[k - 1].row && entries[k].col == entries[k - 1].col) {
        const Entry& later = entries[k].line > entries[k - 1].line ? entries[k] : entries[k - 1];
        const Entry& first = entries[k].line > entries[k - 1].line ? entries[k - 1] : entries[k];
        fail(later.line, "entry (" + std::to_string(later.row + 1) + ", " +
                             std::to_string(later.col + 1) + ") appears twice (first on line " +
                             std::to_string(first.line) + ")");
      }
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(entries.size() * (symmetric_ ? 2 : 1));
    for (const Entry& e : entries) {
      if (e.value == 0.0) continue;
      triplets.emplace_back(e.row, e.col, e.value);
      if (symmetric_ && e.row != e.col) triplets.emplace_back(e.col, e.row, e.value);
    }
    SparseMatrix a(static_cast<Index>(rows_), static_cast<Index>(cols_));
    a.setFromTriplets(triplets.begin(), triplets.end());
    a.makeCompressed();
    return a;
  }

  std::string file_;
  bool unterminated_ = false;
  std::vector<std::string> lines_;
  bool coordinate_ = true;
  bool integer_ = false;
  bool symmetric_ = false;
  long long rows_ = 0;
  long long cols_ = 0;
  long long declared_ = 0;
  size_t cursor_ = 0;
};

}  // namespace

SparseMatrix read_matrix_market(const std::filesystem::path& path) {
  return MatrixMarketReader(path).read();
}

}  // namespace rub
