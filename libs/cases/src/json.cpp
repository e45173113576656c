#include "json.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rub::detail {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof(buf), "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, r.ptr);
}

namespace {

// A recursive-descent walk over JSON text that follows one path and skips the rest.
// A member name may itself hold dots ("element.3"): a member matches when the rest
// of the path starts with its name followed by a dot or the end.
class PathReader {
 public:
  PathReader(std::string_view text, std::string_view path) : s_(text), path_(path) {}

  std::optional<double> run() {
    std::optional<double> found;
    if (!value(0, &found)) return std::nullopt;
    space();
    return at_ == s_.size() ? found : std::nullopt;
  }

 private:
  static constexpr size_t kOff = std::string_view::npos;  // a value off the path

  void space() {
    while (at_ < s_.size() && (s_[at_] == ' ' || s_[at_] == '\n' || s_[at_] == '\r' || s_[at_] == '\t'))
      ++at_;
  }
  bool literal(std::string_view word) {
    if (s_.substr(at_, word.size()) != word) return false;
    at_ += word.size();
    return true;
  }
  // A string's raw text (escapes kept: member names of summary.json have none).
  bool string(std::string_view* out) {
    if (at_ >= s_.size() || s_[at_] != '"') return false;
    const size_t begin = ++at_;
    while (at_ < s_.size() && s_[at_] != '"') at_ += s_[at_] == '\\' ? 2 : 1;
    if (at_ >= s_.size()) return false;
    *out = s_.substr(begin, at_++ - begin);
    return true;
  }
  // Where the path goes on below a member or element called `name` of a value at
  // path offset `from`: the offset past "name." (path_.size() past the last one),
  // or kOff when the member is not on the path.
  size_t below(size_t from, std::string_view name) const {
    if (from == kOff || from >= path_.size() || path_.substr(from, name.size()) != name) return kOff;
    const size_t end = from + name.size();
    if (end == path_.size()) return end;
    return path_[end] == '.' ? end + 1 : kOff;
  }
  // One value; *found set when the path ends on it (from == path_.size()).
  bool value(size_t from, std::optional<double>* found) {
    space();
    if (at_ >= s_.size()) return false;
    const bool target = from == path_.size();
    const char c = s_[at_];
    if (c == '{') return object(from, found);
    if (c == '[') return array(from, found);
    if (c == '"') {
      std::string_view skipped;
      return string(&skipped);
    }
    for (const auto& [word, x] : {std::pair{"true", 1.0}, std::pair{"false", 0.0}})
      if (literal(word)) {
        if (target) *found = x;
        return true;
      }
    if (literal("null")) return true;
    const std::string number(s_.substr(at_, std::min<size_t>(64, s_.size() - at_)));
    char* end = nullptr;
    const double x = std::strtod(number.c_str(), &end);
    if (end == number.c_str()) return false;
    at_ += static_cast<size_t>(end - number.c_str());
    if (target) *found = x;
    return true;
  }
  bool object(size_t from, std::optional<double>* found) {
    ++at_;
    space();
    if (at_ < s_.size() && s_[at_] == '}') return ++at_, true;
    for (;;) {
      space();
      std::string_view name;
      if (!string(&name)) return false;
      space();
      if (at_ >= s_.size() || s_[at_++] != ':') return false;
      if (!value(below(from, name), found)) return false;
      space();
      if (at_ < s_.size() && s_[at_] == ',') {
        ++at_;
        continue;
      }
      return at_ < s_.size() && s_[at_++] == '}';
    }
  }
  bool array(size_t from, std::optional<double>* found) {
    ++at_;
    space();
    if (at_ < s_.size() && s_[at_] == ']') return ++at_, true;
    for (size_t index = 0;; ++index) {
      if (!value(below(from, std::to_string(index)), found)) return false;
      space();
      if (at_ < s_.size() && s_[at_] == ',') {
        ++at_;
        continue;
      }
      return at_ < s_.size() && s_[at_++] == ']';
    }
  }

  std::string_view s_;
  std::string_view path_;
  size_t at_ = 0;
};

}  // namespace

std::optional<double> json_number_at(std::string_view text, std::string_view path) {
  if (path.empty()) return std::nullopt;
  return PathReader(text, path).run();
}

}  // namespace rub::detail
