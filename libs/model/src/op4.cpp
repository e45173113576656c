// NASTRAN OUTPUT4 reader (binary files go to op4_binary.cpp), ASCII (formatted) form: header `NCOL
// NROW FORM TYPE NAME FORMAT` (4I8, A8, a Fortran format such as 1P,3E23.16), then per column `ICOL
// IROW NW` (3I8) and the values in that format; a column ICOL = NCOL+1 ends the matrix. Dense
// columns (IROW > 0: NW values from row IROW), sparse non-BIGMAT strings (IROW = 0, one integer IS
// = IROW + 65536 (L + 1) per string) and BIGMAT strings (NROW < 0 or >= 65536: `L+1 IROW` per
// string), L in words (two per double-precision value). Real single and double precision.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "op4_detail.hpp"
#include "rub/model/error.hpp"
#include "rub/model/input_file.hpp"
#include "rub/model/readers.hpp"
#include "text_input.hpp"

namespace rub {
namespace {

using detail::quote_token;

constexpr long long kMaxDimension = kMaxMatrixDimension;
constexpr long long kBigmatRows = 65536;

using detail::Op4Matrix;

class Op4AsciiReader {
 public:
  Op4AsciiReader(std::string file, std::vector<std::string> lines)
      : file_(std::move(file)), lines_(std::move(lines)) {}

  // Every matrix of the file, in order.
  std::vector<Op4Matrix> read_all() {
    std::vector<Op4Matrix> out;
    while (true) {
      while (next_ < lines_.size() && detail::trim(lines_[next_]).empty()) ++next_;
      if (next_ >= lines_.size()) break;
      out.push_back(read_matrix());
    }
    if (out.empty()) throw input_error(file_, 1, "the file is empty: expected an OUTPUT4 header");
    return out;
  }

 private:
  [[noreturn]] void fail(long line, const std::string& what) const {
    throw input_error(file_, line, what);
  }
  long line_number() const { return static_cast<long>(next_); }  // of the line just taken

  const std::string& take_line(const char* expected) {
    if (next_ >= lines_.size())
      fail(static_cast<long>(std::max<size_t>(lines_.size(), 1)),
           "the file ends inside matrix " + quote_token(name_) + ": expected " + expected);
    return lines_[next_++];
  }

  static std::string_view column(std::string_view line, size_t start, size_t width) {
    if (start >= line.size()) return {};
    return detail::trim(line.substr(start, width));
  }

  long long integer_at(std::string_view line, size_t start, const char* what) const {
    const std::string_view token = column(line, start, 8);
    const auto v = detail::parse_integer(token);
    if (!v)
      fail(line_number(), std::string(what) + " " + quote_token(token) + " (columns " +
                              std::to_string(start + 1) + "-" + std::to_string(start + 8) +
                              "): expected an integer");
    return *v;
  }

  void read_header() {
    const std::string& line = take_line("a header");
    ncol_ = integer_at(line, 0, "NCOL");
    nrow_ = integer_at(line, 8, "NROW");
    form_ = integer_at(line, 16, "FORM");
    type_ = integer_at(line, 24, "TYPE");
    name_ = std::string(column(line, 32, 8));
    if (ncol_ < 1 || ncol_ > kMaxDimension)
      fail(line_number(),
           "NCOL = " + std::to_string(ncol_) + ": must be 1.." + std::to_string(kMaxDimension));
    bigmat_ = nrow_ < 0 || nrow_ >= kBigmatRows;
    nrow_ = std::abs(nrow_);
    if (nrow_ < 1 || nrow_ > kMaxDimension)
      fail(line_number(), "NROW = " + std::to_string(nrow_) + ": must be 1.." +
                              std::to_string(kMaxDimension) + " (negative for BIGMAT)");
    if (type_ != 1 && type_ != 2)
      fail(line_number(), "TYPE = " + std::to_string(type_) +
                              ": expected 1 or 2 (real single or double precision); complex "
                              "matrices are not supported");
    if (name_.empty()) fail(line_number(), "the matrix name (columns 33-40) is blank");
    // Fortran format, e.g. "1P,3E23.16" or "1P,5D16.9".
    std::string format = detail::to_lower(column(line, 40, std::string::npos));
    if (format.rfind("1p,", 0) == 0) format = format.substr(3);
    const size_t e = format.find_first_of("ed");
    const size_t dot = format.find('.', e == std::string::npos ? 0 : e);
    long long per_line = -1;
    long long width = -1;
    if (e != std::string::npos && dot != std::string::npos) {
      per_line = detail::parse_integer(format.substr(0, e)).value_or(-1);
      width = detail::parse_integer(format.substr(e + 1, dot - e - 1)).value_or(-1);
    }
    if (format.empty()) {
      per_line_ = 5;  // the default of NASTRAN's OUTPUT4
      width_ = 16;
    } else if (per_line < 1 || per_line > 100 || width < 2 || width > 100) {
      fail(line_number(), "number format " + quote_token(column(line, 40, std::string::npos)) +
                              ": expected a Fortran format such as 1P,3E23.16");
    } else {
      per_line_ = static_cast<size_t>(per_line);
      width_ = static_cast<size_t>(width);
    }
  }

  // Reads `count` values laid out per_line_ to a line, width_ columns each.
  void read_values(long long count, std::vector<double>* values) {
    values->clear();
    while (static_cast<long long>(values->size()) < count) {
      const std::string& line = take_line("a line of values");
      const size_t on_line =
          std::min<size_t>(per_line_, static_cast<size_t>(count) - values->size());
      for (size_t k = 0; k < on_line; ++k) {
        const std::string_view token = column(line, k * width_, width_);
        if (token.empty())
          fail(line_number(), "value " + std::to_string(k + 1) + " of the line (columns " +
                                  std::to_string(k * width_ + 1) + "-" +
                                  std::to_string((k + 1) * width_) + ") is missing: expected " +
                                  std::to_string(on_line) + " values on this line");
        const auto v = detail::parse_nastran_real(token);
        if (!v) fail(line_number(), "value " + quote_token(token) + ": expected a real number");
        if (!std::isfinite(*v))
          fail(line_number(), "value " + quote_token(token) + ": must be finite");
        values->push_back(*v);
      }
      if (column(line, on_line * width_, std::string::npos).size() > 0)
        fail(line_number(),
             "more than the " + std::to_string(on_line) + " values expected on this line");
    }
  }

  void add(long long first_row, const std::vector<double>& values, long long col, long line) {
    if (first_row < 1 || first_row + static_cast<long long>(values.size()) - 1 > nrow_)
      fail(line, "rows " + std::to_string(first_row) + ".." +
                     std::to_string(first_row + static_cast<long long>(values.size()) - 1) +
                     " of column " + std::to_string(col) + " out of range 1.." +
                     std::to_string(nrow_));
    if (first_row <= last_row_)
      fail(line, "rows of column " + std::to_string(col) + " overlap or go backwards (row " +
                     std::to_string(first_row) + " after row " + std::to_string(last_row_) + ")");
    for (size_t k = 0; k < values.size(); ++k)
      if (values[k] != 0.0)
        triplets_.emplace_back(static_cast<Index>(first_row - 1 + static_cast<long long>(k)),
                               static_cast<Index>(col - 1), values[k]);
    last_row_ = first_row + static_cast<long long>(values.size()) - 1;
  }

  void read_sparse_column(long long col, long long words) {
    const long long per_value = type_ == 2 ? 2 : 1;
    std::vector<double> values;
    while (words > 0) {
      const std::string& line = take_line("a string header");
      const long line_no = line_number();
      long long length = 0;  // L, words of values
      long long row = 0;
      if (bigmat_) {
        length = integer_at(line, 0, "string length L+1") - 1;
        row = integer_at(line, 8, "string row");
        words -= length + 2;
      } else {
        const auto is = detail::parse_integer(detail::trim(line));
        if (!is || *is < 65536)
          fail(line_no, "string header " + quote_token(line) +
                            ": expected one integer IS = IROW + 65536 (L + 1)");
        length = (*is >> 16) - 1;
        row = *is - ((length + 1) << 16);
        words -= length + 1;
      }
      if (length < per_value || length % per_value != 0 || words < 0)
        fail(line_no, "string of " + std::to_string(length) + " words in column " +
                          std::to_string(col) + ": expected a positive multiple of " +
                          std::to_string(per_value) + " within the column's word count");
      read_values(length / per_value, &values);
      add(row, values, col, line_no);
    }
  }

  Op4Matrix read_matrix() {
    read_header();
    const long header_line = line_number();
    triplets_.clear();
    long long previous = 0;
    std::vector<double> values;
    while (true) {
      const std::string& line = take_line("a column record 'ICOL IROW NW'");
      const long line_no = line_number();
      const long long col = integer_at(line, 0, "ICOL");
      const long long row = integer_at(line, 8, "IROW");
      const long long words = integer_at(line, 16, "NW");
      if (words < 0 || words > 2 * nrow_ + 2 * nrow_ + 2)
        fail(line_no, "NW = " + std::to_string(words) + ": out of range for " +
                          std::to_string(nrow_) + " rows");
      if (col == ncol_ + 1) {  // the terminating record and its dummy value(s)
        read_values(words, &values);
        break;
      }
      if (col < 1 || col > ncol_)
        fail(line_no, "ICOL = " + std::to_string(col) + ": expected 1.." + std::to_string(ncol_) +
                          ", or " + std::to_string(ncol_ + 1) + " to end the matrix");
      if (col <= previous)
        fail(line_no, "column " + std::to_string(col) + " after column " +
                          std::to_string(previous) + ": columns must increase");
      previous = col;
      last_row_ = 0;
      if (row == 0) {
        read_sparse_column(col, words);
      } else {
        if (row < 0) fail(line_no, "IROW = " + std::to_string(row) + ": must be >= 0");
        read_values(words, &values);
        add(row, values, col, line_no);
      }
    }
    (void)header_line;
    Op4Matrix out;
    out.name = name_;
    out.matrix.resize(static_cast<Index>(nrow_), static_cast<Index>(ncol_));
    out.matrix.setFromTriplets(triplets_.begin(), triplets_.end());
    out.matrix.makeCompressed();
    return out;
  }

  std::string file_;
  std::vector<std::string> lines_;
  size_t next_ = 0;
  long long ncol_ = 0, nrow_ = 0, form_ = 0, type_ = 0;
  bool bigmat_ = false;
  std::string name_;
  size_t per_line_ = 5, width_ = 16;
  long long last_row_ = 0;
  std::vector<Eigen::Triplet<double>> triplets_;
};

bool looks_binary(const std::string& bytes) {
  const size_t n = std::min<size_t>(bytes.size(), 64);
  for (size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(bytes[i]);
    if (c == 0 || (c < 32 && c != '\n' && c != '\r' && c != '\t')) return true;
  }
  return false;
}

}  // namespace

SparseMatrix read_op4(const std::filesystem::path& path, const std::string& name) {
  const std::string file = path.string();
  if (std::filesystem::is_directory(path))
    throw InputError(file + ": is a directory, expected a file");
  const std::string bytes = detail::read_bytes(path);
  std::vector<Op4Matrix> matrices = looks_binary(bytes)
                                        ? detail::read_op4_binary(file, bytes)
                                        : Op4AsciiReader(file, detail::read_lines(path)).read_all();
  if (matrices.empty()) throw InputError(file + ": the file holds no OUTPUT4 matrix");
  const std::string wanted(detail::trim(name));
  if (wanted.empty()) return std::move(matrices.front().matrix);
  std::string found;
  for (auto& m : matrices) {
    if (detail::iequals(m.name, wanted)) return std::move(m.matrix);
    found += (found.empty() ? "" : ", ") + m.name;
  }
  throw InputError(file + ": no OUTPUT4 matrix named '" + wanted + "' (the file has: " + found +
                   ")");
}

}  // namespace rub
