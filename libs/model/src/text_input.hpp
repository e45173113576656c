#pragma once
// Shared text-input helpers of the model readers (private to libs/model):
// reading a file into lines, splitting, strict number parsing (plain C/Fortran
// numbers and NASTRAN's exponent-less and D-exponent forms), message quoting.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rub/model/input_file.hpp"

namespace rub::detail {

// The file's lines without their line ends ("\n" or "\r\n"); throws InputError
// when the file cannot be opened or read. *unterminated (may be null) is set
// when the last line has no line end: a truncated file, if that line holds data.
// The file is checked first (check_input_file: a regular file of at most `limit`
// bytes; `what` names its kind in messages).
std::vector<std::string> read_lines(const std::filesystem::path& path, bool* unterminated = nullptr,
                                    std::uintmax_t limit = kMaxMatrixFileBytes,
                                    std::string_view what = "matrix file");
// Throws "file:N: the file ends inside this line ..." for an unterminated last line.
[[noreturn]] void fail_unterminated(const std::string& file, size_t line_count);
// The whole file as bytes; throws InputError when it cannot be read.
std::string read_bytes(const std::filesystem::path& path,
                       std::uintmax_t limit = kMaxMatrixFileBytes,
                       std::string_view what = "matrix file");

std::string_view trim(std::string_view text);
std::vector<std::string_view> split_whitespace(std::string_view text);
std::vector<std::string_view> split_char(std::string_view text, char separator);
std::string to_lower(std::string_view text);
bool iequals(std::string_view a, std::string_view b);
// The token in quotes for a message, shortened when long: 'abc'.
std::string quote_token(std::string_view text);

// A whole token as a number, nothing else allowed: optional sign, digits,
// optional fraction and exponent. Accepts "nan"/"inf" (the caller rejects them
// with a precise message); nullopt when not a number or out of range.
std::optional<double> parse_real(std::string_view token);
// A whole token as a base-10 integer (optional sign); nullopt otherwise or on overflow.
std::optional<long long> parse_integer(std::string_view token);
// A NASTRAN real: Fortran forms 1.0E+3, 1.0D+3, 1.0D3, and the exponent-less
// 3.+5 (3e5), 1.-2 (1e-2), -4.5-3, as well as integers ("7"). Blanks around
// the number are allowed, inside it not.
std::optional<double> parse_nastran_real(std::string_view token);

}  // namespace rub::detail
