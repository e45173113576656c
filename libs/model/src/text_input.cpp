#include "text_input.hpp"

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>

#include "rub/model/error.hpp"

namespace rub::detail {

std::string read_bytes(const std::filesystem::path& path, std::uintmax_t limit,
                       std::string_view what) {
  check_input_file(path, limit, what);
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw InputError(path.string() + ": cannot open file" +
                     (err ? std::string(" (") + std::strerror(err) + ")" : std::string()));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError(path.string() + ": cannot read file");
  return buffer.str();
}

std::vector<std::string> read_lines(const std::filesystem::path& path, bool* unterminated,
                                    std::uintmax_t limit, std::string_view what) {
  const std::string bytes = read_bytes(path, limit, what);
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < bytes.size()) {
    size_t end = bytes.find('\n', start);
    if (end == std::string::npos) end = bytes.size();
    size_t stop = end;
    if (stop > start && bytes[stop - 1] == '\r') --stop;
    lines.emplace_back(bytes, start, stop - start);
    start = end + 1;
  }
  if (unterminated) *unterminated = !bytes.empty() && bytes.back() != '\n';
  return lines;
}

void fail_unterminated(const std::string& file, size_t line_count) {
  throw input_error(file, static_cast<long>(line_count),
                    "the file ends inside this line (no line end): the file looks truncated; "
                    "if the line is complete, end it with a newline");
}

std::string_view trim(std::string_view text) {
  const auto is_space = [](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
  };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

std::vector<std::string_view> split_whitespace(std::string_view text) {
  std::vector<std::string_view> tokens;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    const size_t start = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i > start) tokens.push_back(text.substr(start, i - start));
  }
  return tokens;
}

std::vector<std::string_view> split_char(std::string_view text, char separator) {
  std::vector<std::string_view> fields;
  size_t start = 0;
  while (true) {
    const size_t pos = text.find(separator, start);
    if (pos == std::string_view::npos) {
      fields.push_back(text.substr(start));
      return fields;
    }
    fields.push_back(text.substr(start, pos - start));
    start = pos + 1;
  }
}

std::string to_lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

std::string quote_token(std::string_view text) {
  std::string out = "'";
  const size_t limit = 40;
  for (size_t i = 0; i < text.size() && i < limit; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    out += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
  }
  if (text.size() > limit) out += "...";
  return out + "'";
}

std::optional<double> parse_real(std::string_view token) {
  if (token.empty()) return std::nullopt;
  if (token.front() == '+') {
    token.remove_prefix(1);
    if (token.empty() || token.front() == '-' || token.front() == '+') return std::nullopt;
  }
  double value = 0.0;
  const char* first = token.data();
  const char* last = first + token.size();
  const auto [ptr, ec] = std::from_chars(first, last, value, std::chars_format::general);
  if (ec != std::errc() || ptr != last) return std::nullopt;
  return value;
}

std::optional<long long> parse_integer(std::string_view token) {
  if (token.empty()) return std::nullopt;
  if (token.front() == '+') {
    token.remove_prefix(1);
    if (token.empty() || token.front() == '-') return std::nullopt;
  }
  long long value = 0;
  const char* first = token.data();
  const char* last = first + token.size();
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last) return std::nullopt;
  return value;
}

std::optional<double> parse_nastran_real(std::string_view token) {
  token = trim(token);
  if (token.empty()) return std::nullopt;
  // Split into mantissa [sign] digits [. digits] and exponent.
  size_t i = 0;
  std::string normal;
  if (token[i] == '+' || token[i] == '-') normal += token[i++];
  size_t digits = 0;
  while (i < token.size() && std::isdigit(static_cast<unsigned char>(token[i]))) {
    normal += token[i++];
    ++digits;
  }
  if (i < token.size() && token[i] == '.') {
    normal += token[i++];
    while (i < token.size() && std::isdigit(static_cast<unsigned char>(token[i]))) {
      normal += token[i++];
      ++digits;
    }
  }
  if (digits == 0) return std::nullopt;
  if (i < token.size()) {
    const char c = token[i];
    if (c == 'e' || c == 'E' || c == 'd' || c == 'D') {
      ++i;
    } else if (c != '+' && c != '-') {
      return std::nullopt;  // exponent-less form needs a sign
    }
    normal += 'e';
    if (i < token.size() && (token[i] == '+' || token[i] == '-')) normal += token[i++];
    size_t exponent_digits = 0;
    while (i < token.size() && std::isdigit(static_cast<unsigned char>(token[i]))) {
      normal += token[i++];
      ++exponent_digits;
    }
    if (exponent_digits == 0 || i != token.size()) return std::nullopt;
  }
  return parse_real(normal);
}

}  // namespace rub::detail
