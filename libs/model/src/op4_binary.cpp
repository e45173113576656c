// Binary OUTPUT4: Fortran unformatted sequential records (a 4-byte length
// before and after each). Record 1: NCOL NROW FORM TYPE and the 8-byte name
// (32-bit words; 64-bit files have 8-byte integers and a 16-byte name). Then
// one record per column: ICOL IROW NW and NW words of values (a double is two
// 4-byte words), IROW = 0 for sparse strings (IS = IROW + 65536 (L + 1), or
// `L+1 IROW` for BIGMAT), ICOL = NCOL + 1 ending the matrix.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "op4_detail.hpp"
#include "rub/model/error.hpp"
#include "rub/model/input_file.hpp"

namespace rub::detail {
namespace {

constexpr long long kMaxDimension = kMaxMatrixDimension;

class Op4BinaryReader {
 public:
  Op4BinaryReader(const std::string& file, const std::string& bytes) : file_(file), b_(bytes) {}

  std::vector<Op4Matrix> read_all() {
    detect();
    std::vector<Op4Matrix> out;
    while (pos_ < b_.size()) out.push_back(read_matrix());
    return out;
  }

 private:
  [[noreturn]] void fail(size_t offset, const std::string& what) const {
    throw InputError(file_ + ": byte " + std::to_string(offset) + ": " + what);
  }

  uint64_t raw(size_t at, size_t size) const {
    unsigned char c[8] = {};
    std::memcpy(c, b_.data() + at, size);
    if (swap_) std::reverse(c, c + size);
    uint64_t v = 0;
    if (size == 4) {
      uint32_t w;
      std::memcpy(&w, c, 4);
      v = w;
    } else {
      std::memcpy(&v, c, 8);
    }
    return v;
  }
  long long integer(size_t at) const {
    const uint64_t v = raw(at, int_size_);
    return int_size_ == 4 ? static_cast<int32_t>(static_cast<uint32_t>(v))
                          : static_cast<long long>(v);
  }
  double real(size_t at) const {
    if (real_size_ == 4) {
      const auto w = static_cast<uint32_t>(raw(at, 4));
      float f;
      std::memcpy(&f, &w, 4);
      return f;
    }
    const uint64_t w = raw(at, 8);
    double d;
    std::memcpy(&d, &w, 8);
    return d;
  }

  // The first record's length tells the byte order and the word size.
  void detect() {
    if (b_.size() < 4) fail(0, "the file is too short for an OUTPUT4 header");
    for (const bool swap : {false, true}) {
      swap_ = swap;
      const auto n = static_cast<uint32_t>(raw(0, 4));
      if (n == 24 || n == 48) {
        int_size_ = n == 24 ? 4 : 8;
        return;
      }
    }
    fail(0, "not a binary OUTPUT4 file: expected a header record of 24 or 48 bytes");
  }

  // Payload [*start, *end) of the record at pos_; moves pos_ past it.
  void record(size_t* start, size_t* end) {
    if (pos_ + 4 > b_.size()) fail(pos_, "the file ends inside a record length");
    const uint64_t n = raw(pos_, 4);
    if (n > b_.size() || pos_ + 8 + n > b_.size())
      fail(pos_, "record of " + std::to_string(n) + " bytes runs past the end of the file (" +
                     std::to_string(b_.size()) + " bytes)");
    if (raw(pos_ + 4 + n, 4) != n)
      fail(pos_ + 4 + n,
           "the record's closing length differs from its opening length " + std::to_string(n));
    *start = pos_ + 4;
    *end = pos_ + 4 + n;
    pos_ = *end + 4;
  }

  void add(long long first_row, size_t at, size_t count, long long col, size_t offset) {
    if (first_row < 1 || first_row + static_cast<long long>(count) - 1 > nrow_)
      fail(offset, "rows " + std::to_string(first_row) + ".." +
                       std::to_string(first_row + static_cast<long long>(count) - 1) +
                       " of column " + std::to_string(col) + " out of range 1.." +
                       std::to_string(nrow_));
    if (first_row <= last_row_)
      fail(offset, "rows of column " + std::to_string(col) + " overlap or go backwards");
    for (size_t k = 0; k < count; ++k) {
      const double v = real(at + k * real_size_);
      if (!std::isfinite(v))
        fail(at + k * real_size_, "value of row " +
                                      std::to_string(first_row + static_cast<long long>(k)) +
                                      ", column " + std::to_string(col) + " is not finite");
      if (v != 0.0)
        triplets_.emplace_back(static_cast<Index>(first_row - 1 + static_cast<long long>(k)),
                               static_cast<Index>(col - 1), v);
    }
    last_row_ = first_row + static_cast<long long>(count) - 1;
  }

  Op4Matrix read_matrix() {
    size_t start = 0, end = 0;
    const size_t header_at = pos_;
    record(&start, &end);
    if (end - start != 6 * static_cast<size_t>(int_size_))
      fail(header_at, "header record of " + std::to_string(end - start) + " bytes: expected " +
                          std::to_string(6 * int_size_));
    const long long ncol = integer(start);
    nrow_ = integer(start + int_size_);
    const long long type = integer(start + 3 * int_size_);
    std::string name(b_, start + 4 * int_size_, 2 * int_size_);
    name.erase(std::remove_if(name.begin(), name.end(), [](char c) { return c == ' ' || c == 0; }),
               name.end());
    const bool bigmat = nrow_ < 0 || nrow_ >= 65536;
    if (nrow_ >= -kMaxDimension && nrow_ <= kMaxDimension) nrow_ = std::abs(nrow_);
    if (ncol < 1 || ncol > kMaxDimension || nrow_ < 1 || nrow_ > kMaxDimension)
      fail(header_at, "matrix " + name + " is " + std::to_string(nrow_) + " x " +
                          std::to_string(ncol) + ": dimensions must be 1.." +
                          std::to_string(kMaxDimension));
    if (type != 1 && type != 2)
      fail(header_at, "matrix " + name + ": TYPE = " + std::to_string(type) +
                          ": expected 1 or 2 (real); complex matrices are not supported");
    real_size_ = (int_size_ == 8 || type == 2) ? 8 : 4;
    const long long per_value = real_size_ / 4 / (int_size_ / 4);  // words per value
    triplets_.clear();
    long long previous = 0;
    while (true) {
      if (pos_ >= b_.size())
        fail(pos_, "the file ends inside matrix " + name +
                       ": expected columns up to the terminating column " +
                       std::to_string(ncol + 1));
      const size_t at = pos_;
      record(&start, &end);
      if (end - start < 3 * static_cast<size_t>(int_size_))
        fail(at, "column record of " + std::to_string(end - start) + " bytes is too short");
      const long long col = integer(start);
      const long long row = integer(start + int_size_);
      const long long words = integer(start + 2 * int_size_);
      if (col == ncol + 1) break;
      if (col < 1 || col > ncol || col <= previous)
        fail(at, "ICOL = " + std::to_string(col) + ": expected a column " +
                     std::to_string(previous + 1) + ".." + std::to_string(ncol) + " or " +
                     std::to_string(ncol + 1) + " to end the matrix");
      previous = col;
      last_row_ = 0;
      size_t p = start + 3 * int_size_;
      if (words < 0 || static_cast<unsigned long long>(words) > (end - p) / int_size_ ||
          static_cast<unsigned long long>(words) * int_size_ != end - p)
        fail(at, "NW = " + std::to_string(words) + " words do not fill the column record's " +
                     std::to_string(end - p) + " bytes");
      if (row > 0) {
        if (words % per_value != 0)
          fail(at, "NW = " + std::to_string(words) + ": not a whole number of values");
        add(row, p, static_cast<size_t>(words / per_value), col, at);
        continue;
      }
      if (row < 0) fail(at, "IROW = " + std::to_string(row) + ": must be >= 0");
      while (p < end) {  // sparse strings
        const size_t string_at = p;
        long long length = 0, first = 0;
        const size_t head = (bigmat ? 2 : 1) * static_cast<size_t>(int_size_);
        if (p + head > end) fail(string_at, "a string header runs past its column record");
        if (bigmat) {
          length = std::max(integer(p), 1LL) - 1;
          first = integer(p + int_size_);
        } else {
          const long long is = integer(p);
          length = is < 65536 ? 0 : (is >> 16) - 1;
          first = is - ((length + 1) << 16);
        }
        p += head;
        if (length < per_value || length % per_value != 0 ||
            static_cast<unsigned long long>(length) > (end - p) / int_size_)
          fail(string_at, "string of " + std::to_string(length) + " words in column " +
                              std::to_string(col) +
                              ": expected a positive whole number of values within the record");
        add(first, p, static_cast<size_t>(length / per_value), col, string_at);
        p += static_cast<size_t>(length) * int_size_;
      }
    }
    Op4Matrix out;
    out.name = name;
    out.matrix.resize(static_cast<Index>(nrow_), static_cast<Index>(ncol));
    out.matrix.setFromTriplets(triplets_.begin(), triplets_.end());
    out.matrix.makeCompressed();
    return out;
  }

  const std::string& file_;
  const std::string& b_;
  size_t pos_ = 0;
  bool swap_ = false;
  size_t int_size_ = 4;
  size_t real_size_ = 8;
  long long nrow_ = 0;
  long long last_row_ = 0;
  std::vector<Eigen::Triplet<double>> triplets_;
};

}  // namespace

std::vector<Op4Matrix> read_op4_binary(const std::string& file, const std::string& bytes) {
  return Op4BinaryReader(file, bytes).read_all();
}

}  // namespace rub::detail
