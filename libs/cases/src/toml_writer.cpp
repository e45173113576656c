#include "toml_writer.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace rub::detail {
namespace {

std::string key_text(std::string_view k) {
  bool bare = !k.empty();
  for (char c : k)
    bare = bare && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
  if (bare) return std::string(k);
  std::string out = "\"";
  for (char c : k) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string string_text(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          out += buf;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

std::string double_text(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof(buf), x);
  std::string s(buf, res.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

bool is_table_array(const toml::node& n) {
  const toml::array* a = n.as_array();
  if (!a || a->empty()) return false;
  for (const auto& e : *a)
    if (!e.is_table() || e.as_table()->is_inline()) return false;
  return true;
}

bool is_section(const toml::node& n) {
  return (n.is_table() && !n.as_table()->is_inline()) || is_table_array(n);
}

void write_table(std::ostringstream& out, const toml::table& t, const std::string& prefix) {
  // `title` and an element's `type` first, then the other plain keys in order.
  for (const char* first : {"title", "type"})
    if (const toml::node* v = t.get(first); v && !is_section(*v))
      out << first << " = " << toml_value_text(*v) << "\n";
  for (auto&& [k, v] : t)
    if (!is_section(v) && k.str() != "title" && k.str() != "type")
      out << key_text(k.str()) << " = " << toml_value_text(v) << "\n";
  for (auto&& [k, v] : t) {
    const std::string name = prefix.empty() ? key_text(k.str()) : prefix + "." + key_text(k.str());
    if (v.is_table() && !v.as_table()->is_inline()) {
      out << "\n[" << name << "]\n";
      write_table(out, *v.as_table(), name);
    } else if (is_table_array(v)) {
      for (const auto& e : *v.as_array()) {
        out << "\n[[" << name << "]]\n";
        write_table(out, *e.as_table(), name);
      }
    }
  }
}

}  // namespace

std::string toml_value_text(const toml::node& n) {
  if (auto v = n.as_floating_point()) return double_text(v->get());
  if (auto v = n.as_integer()) return std::to_string(v->get());
  if (auto v = n.as_boolean()) return v->get() ? "true" : "false";
  if (auto v = n.as_string()) return string_text(v->get());
  if (auto a = n.as_array()) {
    std::string out = "[";
    for (size_t i = 0; i < a->size(); ++i)
      out += (i ? ", " : "") + toml_value_text(*a->get(i));
    return out + "]";
  }
  if (auto t = n.as_table()) {
    std::string out = "{";
    bool first = true;
    for (auto&& [k, v] : *t) {
      out += (first ? " " : ", ") + key_text(k.str()) + " = " + toml_value_text(v);
      first = false;
    }
    return out + (first ? "}" : " }");
  }
  std::ostringstream s;  // dates and times
  if (auto d = n.as_date()) s << d->get();
  else if (auto tm = n.as_time()) s << tm->get();
  else if (auto dt = n.as_date_time()) s << dt->get();
  return s.str();
}

std::string write_toml(const toml::table& root) {
  std::ostringstream out;
  write_table(out, root, "");
  return out.str();
}

}  // namespace rub::detail
