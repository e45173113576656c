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

// The option being applied, for messages: "case.toml: --set text: what".
struct Option {
  const CaseContext& ctx;
  const char* name;  // "--set" or "--unset"
  const std::string& text;
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(ctx.file + ": " + name + " " + text + ": " + what);
  }
};

std::vector<Segment> split_path(const Option& opt, const std::string& path) {
  std::vector<Segment> out;
  size_t i = 0;
  auto push_key = [&](std::string key) {
    bool digits = !key.empty();
    for (char c : key) digits = digits && std::isdigit(static_cast<unsigned char>(c));
    // At most 9 digits: std::stol would throw std::out_of_range past 19 (found by fuzz_case_toml),
    // and no case holds a billion entries of anything.
    if (digits && key.size() > 9) opt.fail("array index " + key + " is out of range");
    Segment s;
    if (digits) s.index = std::stol(key);
    else s.key = std::move(key);
    if (digits && s.index < 1) opt.fail("array indices start at 1");
    out.push_back(std::move(s));
  };
  while (i <= path.size()) {
    std::string key;
    if (i < path.size() && path[i] == '"') {
      const size_t close = path.find('"', i + 1);
      if (close == std::string::npos) opt.fail("unterminated quote in the key");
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
          opt.fail("bad character '" + std::string(1, c) + "' in the key");
      if (key.empty()) opt.fail("empty key segment");
      push_key(key);
      i = end;
    }
    while (i < path.size() && path[i] == '[') {
      const size_t close = path.find(']', i);
      if (close == std::string::npos) opt.fail("missing ']'");
      push_key(path.substr(i + 1, close - i - 1));
      if (out.back().index == 0) opt.fail("expected a number inside [ ]");
      i = close + 1;
    }
    if (i >= path.size()) break;
    if (path[i] != '.') opt.fail("expected '.' after a key");
    ++i;
    if (i == path.size()) opt.fail("key ends with '.'");
  }
  if (out.empty()) opt.fail("empty key");
  if (out.front().index > 0) opt.fail("the path must start with a key");
  return out;
}

// The dotted --set path of segs, as messages name keys ("element.2.clearance").
std::string canonical_path(const std::vector<Segment>& segs) {
  std::string out;
  for (const Segment& s : segs)
    out += (out.empty() ? "" : ".") + (s.index > 0 ? std::to_string(s.index) : s.key);
  return out;
}

// The node that holds the last segment of segs (an array for an index, else a
// table), after walking the others from root. create (--set): a missing table on
// the way is made (an array when an index follows), and an index may be one past
// the end (appending a table on the way); otherwise (--unset) every key and entry
// must be there.
toml::node* container_of_last(toml::table& root, const std::vector<Segment>& segs, bool create,
                              const Option& opt) {
  toml::node* current = &root;
  for (size_t k = 0; k < segs.size(); ++k) {
    const Segment& s = segs[k];
    const bool last = k + 1 == segs.size();
    if (s.index > 0) {
      toml::array* a = current->as_array();
      if (!a) opt.fail("'" + segs[k - 1].key + "' is not an array");
      const auto n = static_cast<long>(a->size());
      if (s.index > n + (create ? 1 : 0))
        opt.fail("index " + std::to_string(s.index) + " but '" + segs[k - 1].key + "' has " +
                 std::to_string(n) + " entries");
      if (last) return current;
      if (s.index == n + 1) a->push_back(toml::table{});
      current = a->get(static_cast<size_t>(s.index - 1));
      if (!current->is_table()) opt.fail("entry " + std::to_string(s.index) + " is not a table");
      continue;
    }
    toml::table* t = current->as_table();
    if (!t) opt.fail("'" + (k > 0 ? segs[k - 1].key : s.key) + "' is not a table");
    if (!create && !t->contains(s.key)) {
      const std::vector<Segment> upto(segs.begin(), segs.begin() + static_cast<long>(k) + 1);
      opt.fail("no key '" + canonical_path(upto) + "' in the case");
    }
    if (last) return current;
    toml::node* next = t->get(s.key);
    if (!next) {
      if (segs[k + 1].index > 0) t->insert(s.key, toml::array{});
      else t->insert(s.key, toml::table{});
      next = t->get(s.key);
    }
    if (!next->is_table() && !next->is_array()) opt.fail("'" + s.key + "' is a value, not a table");
    current = next;
  }
  return current;
}

}  // namespace

void apply_override(toml::table& root, const std::string& text, CaseContext& ctx) {
  const Option opt{ctx, "--set", text};
  const size_t eq = text.find('=');
  if (eq == std::string::npos) opt.fail("expected key=value");
  std::string path = text.substr(0, eq);
  std::string value = text.substr(eq + 1);
  while (!path.empty() && std::isspace(static_cast<unsigned char>(path.back()))) path.pop_back();
  while (!value.empty() && std::isspace(static_cast<unsigned char>(value.front())))
    value.erase(value.begin());
  const std::vector<Segment> segs = split_path(opt, path);

  // The value: any TOML value; a bare word is a string.
  toml::table parsed;
  bool ok = false;
  try {
    parsed = toml::parse(std::string_view("v = " + value + "\n"), std::string_view("--set"));
    ok = parsed.contains("v");
  } catch (const toml::parse_error&) {
  }
  if (!ok) {
    if (value.empty()) opt.fail("missing value after '='");
    parsed = toml::table{};
    parsed.insert("v", value);
  }

  toml::node* container = container_of_last(root, segs, true, opt);
  const Segment& s = segs.back();
  if (s.index > 0) {
    toml::array* a = container->as_array();
    if (s.index == static_cast<long>(a->size()) + 1) a->push_back(*parsed.get("v"));
    else a->replace(a->cbegin() + (s.index - 1), *parsed.get("v"));
  } else {
    container->as_table()->insert_or_assign(s.key, *parsed.get("v"));
  }
  ctx.overrides[canonical_path(segs)] = "--set " + text;
}

void apply_removal(toml::table& root, const std::string& path, CaseContext& ctx) {
  const Option opt{ctx, "--unset", path};
  if (path.find('=') != std::string::npos) opt.fail("expected a key without a value");
  const std::vector<Segment> segs = split_path(opt, path);
  toml::node* container = container_of_last(root, segs, false, opt);
  const Segment& s = segs.back();
  if (s.index > 0) {
    toml::array* a = container->as_array();
    a->erase(a->cbegin() + (s.index - 1));
  } else {
    container->as_table()->erase(s.key);
  }
  ctx.overrides[canonical_path(segs)] = "--unset " + path;
}

}  // namespace rub::detail
