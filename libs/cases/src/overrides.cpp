// --set key=value: overrides applied to the parsed case table before checking.
//
// Syntax: a dotted path of table keys, then '=', then a TOML value.
//   timedomain.dt_max=1e-5          speed.schedule="ramp"  (or speed.schedule=ramp)
//   element.2.clearance=2e-4        element[2].clearance=2e-4   (1-based, as in messages)
//   initial.displacement."disk.x"=1e-4     output.channels=["disk.x","disk.y"]
// A missing table on the way is created; element.N with N one past the last
// [[element]] appends a new element table. A value that is not valid TOML is
// taken as a bare string.
//
// --unset takes the same dotted path and removes that key, or that array entry
// (element.2 removes the second [[element]]; later elements move up by one).

#include "overrides.hpp"

#include <cctype>

#include "rub/model/error.hpp"

namespace rub::detail {
namespace {

struct Segment {
  std::string key;
  long index = 0;  // > 0: an array index (1-based)
};

[[noreturn]] void bad_set(const CaseContext& ctx, const std::string& text, const std::string& what) {
  throw InputError(ctx.file + ": --set " + text + ": " + what);
}

std::vector<Segment> split_path(const CaseContext& ctx, const std::string& text,
                                const std::string& path) {
  std::vector<Segment> out;
  size_t i = 0;
  auto push_key = [&](std::string key) {
    bool digits = !key.empty();
    for (char c : key) digits = digits && std::isdigit(static_cast<unsigned char>(c));
    Segment s;
    if (digits) s.index = std::stol(key);
    else s.key = std::move(key);
    if (digits && s.index < 1) bad_set(ctx, text, "array indices start at 1");
    out.push_back(std::move(s));
  };
  while (i <= path.size()) {
    std::string key;
    if (i < path.size() && path[i] == '"') {
      const size_t close = path.find('"', i + 1);
      if (close == std::string::npos) bad_set(ctx, text, "unterminated quote in the key");
      key = path.substr(i + 1, close - i - 1);
      i = close + 1;
      Segment s;
      s.key = key;
      out.push_back(std::move(s));
    } else {
      size_t end = i;
      while (end < path.size() && path[end] != '.' && path[end] != '[') ++end;
      key = path.substr(i, end - i);
      for (char c : key)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
          bad_set(ctx, text, "bad character '" + std::string(1, c) + "' in the key");
      if (key.empty()) bad_set(ctx, text, "empty key segment");
      push_key(key);
      i = end;
    }
    while (i < path.size() && path[i] == '[') {
      const size_t close = path.find(']', i);
      if (close == std::string::npos) bad_set(ctx, text, "missing ']'");
      push_key(path.substr(i + 1, close - i - 1));
      if (out.back().index == 0) bad_set(ctx, text, "expected a number inside [ ]");
      i = close + 1;
    }
    if (i >= path.size()) break;
    if (path[i] != '.') bad_set(ctx, text, "expected '.' after a key");
    ++i;
    if (i == path.size()) bad_set(ctx, text, "key ends with '.'");
  }
  if (out.empty()) bad_set(ctx, text, "empty key");
  if (out.front().index > 0) bad_set(ctx, text, "the path must start with a key");
  return out;
}

}  // namespace

void apply_override(toml::table& root, const std::string& text, CaseContext& ctx) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos) bad_set(ctx, text, "expected key=value");
  std::string path = text.substr(0, eq);
  std::string value = text.substr(eq + 1);
  while (!path.empty() && std::isspace(static_cast<unsigned char>(path.back()))) path.pop_back();
  while (!value.empty() && std::isspace(static_cast<unsigned char>(value.front())))
    value.erase(value.begin());
  const std::vector<Segment> segs = split_path(ctx, text, path);

  // The value: any TOML value; a bare word is a string.
  toml::table parsed;
  bool ok = false;
  try {
    parsed = toml::parse(std::string_view("v = " + value + "\n"), std::string_view("--set"));
    ok = parsed.contains("v");
  } catch (const toml::parse_error&) {
  }
  if (!ok) {
    if (value.empty()) bad_set(ctx, text, "missing value after '='");
    parsed = toml::table{};
    parsed.insert("v", value);
  }

  std::string canonical;
  toml::node* current = &root;
  for (size_t k = 0; k < segs.size(); ++k) {
    const Segment& s = segs[k];
    const bool last = k + 1 == segs.size();
    canonical += (canonical.empty() ? "" : ".") + (s.index > 0 ? std::to_string(s.index) : s.key);
    if (s.index > 0) {
      toml::array* a = current->as_array();
      if (!a) bad_set(ctx, text, "'" + segs[k - 1].key + "' is not an array");
      const auto n = static_cast<long>(a->size());
      if (s.index > n + 1)
        bad_set(ctx, text, "index " + std::to_string(s.index) + " but '" + segs[k - 1].key +
                               "' has " + std::to_string(n) + " entries");
      if (last) {
        if (s.index == n + 1) a->push_back(*parsed.get("v"));
        else a->replace(a->cbegin() + (s.index - 1), *parsed.get("v"));
        break;
      }
      if (s.index == n + 1) a->push_back(toml::table{});
      current = a->get(static_cast<size_t>(s.index - 1));
      if (!current->is_table())
        bad_set(ctx, text, "entry " + std::to_string(s.index) + " is not a table");
      continue;
    }
    toml::table* t = current->as_table();
    if (!t) bad_set(ctx, text, "'" + (k > 0 ? segs[k - 1].key : s.key) + "' is not a table");
    if (last) {
      t->insert_or_assign(s.key, *parsed.get("v"));
      break;
    }
    toml::node* next = t->get(s.key);
    if (!next) {
      // A missing table on the way: create it (an array when an index follows).
      if (segs[k + 1].index > 0) t->insert(s.key, toml::array{});
      else t->insert(s.key, toml::table{});
      next = t->get(s.key);
    }
    if (!next->is_table() && !next->is_array())
      bad_set(ctx, text, "'" + s.key + "' is a value, not a table");
    current = next;
  }
  ctx.overrides[canonical] = "--set " + text;
}

void apply_removal(toml::table& root, const std::string& path, CaseContext& ctx) {
  const std::string text = path;
  auto bad_unset = [&](const std::string& what) {
    throw InputError(ctx.file + ": --unset " + text + ": " + what);
  };
  if (path.find('=') != std::string::npos) bad_unset("expected a key without a value");
  const std::vector<Segment> segs = split_path(ctx, text, path);
  toml::node* current = &root;
  std::string canonical;
  for (size_t k = 0; k < segs.size(); ++k) {
    const Segment& s = segs[k];
    const bool last = k + 1 == segs.size();
    canonical += (canonical.empty() ? "" : ".") + (s.index > 0 ? std::to_string(s.index) : s.key);
    if (s.index > 0) {
      toml::array* a = current->as_array();
      if (!a) bad_unset("'" + segs[k - 1].key + "' is not an array");
      const auto n = static_cast<long>(a->size());
      if (s.index > n)
        bad_unset("index " + std::to_string(s.index) + " but '" + segs[k - 1].key + "' has " +
                  std::to_string(n) + " entries");
      if (last) {
        a->erase(a->cbegin() + (s.index - 1));
        break;
      }
      current = a->get(static_cast<size_t>(s.index - 1));
      continue;
    }
    toml::table* t = current->as_table();
    if (!t) bad_unset("'" + (k > 0 ? segs[k - 1].key : s.key) + "' is not a table");
    if (!t->contains(s.key)) bad_unset("no key '" + canonical + "' in the case");
    if (last) {
      t->erase(s.key);
      break;
    }
    current = t->get(s.key);
  }
  ctx.overrides[canonical] = "--unset " + text;
}

}  // namespace rub::detail
