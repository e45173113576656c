// read_study: STUDY.toml -> checked, expanded Study (rub/cases/study.hpp).

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "rub/cases/study.hpp"
#include "rub/model/error.hpp"
#include "rub/model/input_file.hpp"
#include "toml_params.hpp"
#include "toml_writer.hpp"

namespace rub {
namespace {

using detail::CaseContext;
using detail::TomlParams;

// SplitMix64 (Steele, Lea, Flood 2014): small, fast, and the same on every platform.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  size_t below(size_t n) { return static_cast<size_t>(next() % n); }

 private:
  uint64_t state_;
};

std::string key_segment(const std::string& k) {
  bool bare = !k.empty();
  for (char c : k)
    bare = bare && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-');
  return bare ? k : "\"" + k + "\"";
}

// The leaves of a table as dotted --set paths: [grid] element.2.clearance = [...]
// (TOML nests unquoted dotted keys) and "element.2.clearance" = [...] both give
// "element.2.clearance". A leaf is any value that is not a table.
void leaves(const toml::table& t, const std::string& prefix,
            std::vector<std::pair<std::string, const toml::node*>>* out) {
  for (auto&& [k, v] : t) {
    const std::string key = std::string(k.str());
    const bool quoted_dots = key.find('.') != std::string::npos;
    // A quoted "a.b.c" is already a dotted path; a key with other odd characters is quoted.
    const std::string seg = quoted_dots ? key : key_segment(key);
    const std::string path = prefix.empty() ? seg : prefix + "." + seg;
    if (v.is_table()) leaves(*v.as_table(), path, out);
    else out->emplace_back(path, &v);
  }
}

std::string where(const CaseContext& ctx, const toml::node& n) {
  return detail::location(ctx, n.source());
}

[[noreturn]] void fail_at(const CaseContext& ctx, const toml::node& n, const std::string& section,
                          const std::string& key, const std::string& what) {
  throw InputError(where(ctx, n) + ": " + section + " " + key + " = " + detail::format_value(n) +
                   ": " + what);
}

// A parameter value as --set text: a number, a string, a boolean (or an array of them).
std::string value_text(const CaseContext& ctx, const toml::node& n, const std::string& section,
                       const std::string& key) {
  if (n.is_table()) fail_at(ctx, n, section, key, "expected a value, not a table");
  if (const auto* d = n.as_floating_point()) {
    if (!std::isfinite(d->get())) fail_at(ctx, n, section, key, "must be finite");
    return toml_float_text(d->get());
  }
  return detail::toml_value_text(n);
}

void add_key(Study* s, const CaseContext& ctx, const toml::node& n, const std::string& section,
             const std::string& key) {
  for (const auto& k : s->keys)
    if (k == key) fail_at(ctx, n, section, key, "the parameter is given twice");
  s->keys.push_back(key);
}

void read_grid(const TomlParams& grid, const CaseContext& ctx, Study* s) {
  std::vector<std::pair<std::string, const toml::node*>> items;
  for (const auto& k : grid.keys()) grid.allow(k);
  leaves(*grid.raw(), "", &items);
  if (items.empty()) throw grid.table_error("no parameters (key = [values, ...])");
  std::vector<std::vector<std::string>> values;
  for (const auto& [key, node] : items) {
    const toml::array* a = node->as_array();
    if (!a || a->empty()) fail_at(ctx, *node, "[grid]", key, "expected a non-empty array of values");
    add_key(s, ctx, *node, "[grid]", key);
    values.emplace_back();
    for (const auto& v : *a) values.back().push_back(value_text(ctx, v, "[grid]", key));
  }
  size_t total = 1;
  for (const auto& v : values) {
    total *= v.size();
    if (total > 1000000) throw grid.table_error("more than 10^6 cases");
  }
  for (size_t i = 0; i < total; ++i) {
    StudyCase c;
    size_t rest = i;
    c.values.resize(values.size());
    for (size_t k = values.size(); k-- > 0;) {
      c.values[k] = values[k][rest % values[k].size()];
      rest /= values[k].size();
    }
    s->cases.push_back(std::move(c));
  }
}

void read_list(const TomlParams& list, const CaseContext& ctx, Study* s) {
  for (const auto& k : list.strings("keys")) {
    const toml::node* n = list.node("keys");
    add_key(s, ctx, *n, "[list]", k);
  }
  if (s->keys.empty()) throw list.error("keys", "expected at least one key");
  const toml::node* rows = list.node("rows");
  if (!rows || !rows->is_array() || rows->as_array()->empty())
    throw list.error("rows", "expected a non-empty array of rows [[v1, v2, ...], ...]");
  for (const auto& row : *rows->as_array()) {
    const toml::array* r = row.as_array();
    if (!r || r->size() != s->keys.size())
      fail_at(ctx, row, "[list]", "rows", "each row has one value per key (" +
                                              std::to_string(s->keys.size()) + ")");
    StudyCase c;
    for (size_t k = 0; k < r->size(); ++k)
      c.values.push_back(value_text(ctx, *r->get(k), "[list]", s->keys[k]));
    s->cases.push_back(std::move(c));
  }
}

void read_sample(const TomlParams& sample, const CaseContext& ctx, Study* s) {
  const std::string method = sample.string("method");
  if (method != "lhs" && method != "random")
    throw sample.error("method", "expected \"lhs\" (Latin hypercube) or \"random\"");
  const long count = sample.integer("count");
  if (count < 1 || count > 1000000) throw sample.error("count", "must be in [1, 10^6]");
  const long seed = sample.integer_or("seed", 1);
  const TomlParams ranges = sample.child("ranges");
  std::vector<std::pair<std::string, const toml::node*>> items;
  for (const auto& k : ranges.keys()) ranges.allow(k);
  leaves(*ranges.raw(), "", &items);
  if (items.empty()) throw ranges.table_error("no parameters (key = [lo, hi])");
  std::vector<std::pair<double, double>> bounds;
  for (const auto& [key, node] : items) {
    const toml::array* a = node->as_array();
    if (!a || a->size() != 2 || !a->get(0)->is_number() || !a->get(1)->is_number())
      fail_at(ctx, *node, "[sample.ranges]", key, "expected [lo, hi], two numbers");
    const double lo = a->get(0)->value<double>().value(), hi = a->get(1)->value<double>().value();
    if (!(std::isfinite(lo) && std::isfinite(hi) && lo < hi))
      fail_at(ctx, *node, "[sample.ranges]", key, "expected finite lo < hi");
    add_key(s, ctx, *node, "[sample.ranges]", key);
    bounds.emplace_back(lo, hi);
  }
  SplitMix64 rng(static_cast<uint64_t>(seed));
  const auto n = static_cast<size_t>(count);
  std::vector<std::vector<double>> u(bounds.size(), std::vector<double>(n));
  for (size_t k = 0; k < bounds.size(); ++k) {
    if (method == "random") {
      for (auto& x : u[k]) x = rng.uniform();
      continue;
    }
    std::vector<size_t> perm(n);
    for (size_t i = 0; i < n; ++i) perm[i] = i;
    for (size_t i = n; i-- > 1;) std::swap(perm[i], perm[rng.below(i + 1)]);  // Fisher-Yates
    for (size_t i = 0; i < n; ++i) u[k][i] = (static_cast<double>(perm[i]) + rng.uniform()) / n;
  }
  for (size_t i = 0; i < n; ++i) {
    StudyCase c;
    for (size_t k = 0; k < bounds.size(); ++k)
      c.values.push_back(toml_float_text(bounds[k].first + u[k][i] * (bounds[k].second - bounds[k].first)));
    s->cases.push_back(std::move(c));
  }
}

void read_metrics(const TomlParams& top, Study* s) {
  if (!top.has("metric")) return;
  for (const TomlParams& m : top.children("metric")) {
    MetricSpec spec;
    spec.name = m.string("name");
    if (spec.name.empty() || spec.name.find_first_of(",\".\n") != std::string::npos)
      throw m.error("name", "expected a non-empty name without commas, quotes or dots");
    for (const auto& other : s->metrics)
      if (other.name == spec.name) throw m.error("name", "two metrics have this name");
    for (const auto& k : s->keys)
      if (k == spec.name) throw m.error("name", "a parameter has this name");
    spec.kind = m.string("kind");
    const auto& kinds = metric_kinds();
    if (std::find(kinds.begin(), kinds.end(), spec.kind) == kinds.end()) {
      std::string list;
      for (const auto& k : kinds) list += (list.empty() ? "" : ", ") + k;
      throw m.error("kind", "expected one of " + list);
    }
    const bool wants_channel = spec.kind == "max" || spec.kind == "final" ||
                               spec.kind == "hb_peak" || spec.kind == "hb_peak_speed";
    if (wants_channel) spec.channel = m.string("channel");
    if (spec.kind == "summary") spec.key = m.string("key");
    if (spec.kind == "max") {
      spec.after = m.number_or("after", 0.0);
      spec.abs = m.boolean_or("abs", true);
    }
    if (spec.kind == "max_wear" || spec.kind == "lobes") {
      spec.element = m.integer_or("element", 0);
      if (spec.element < 0) throw m.error("element", "must be >= 1 (0: any liner)");
    }
    const bool hb_only = spec.kind == "hb_peak" || spec.kind == "hb_peak_speed" || spec.kind == "stable";
    const bool tm_only = spec.kind == "max_wear" || spec.kind == "lobes";
    if (hb_only && s->program != StudyProgram::rubhb)
      throw m.error("kind", "needs program = \"rubhb\"");
    if (tm_only && s->program != StudyProgram::rubtm)
      throw m.error("kind", "needs program = \"rubtm\"");
    m.check_unknown();
    s->metrics.push_back(std::move(spec));
  }
}

std::vector<std::string> set_texts(const TomlParams& t, const CaseContext& ctx, const char* section) {
  std::vector<std::pair<std::string, const toml::node*>> items;
  for (const auto& k : t.keys()) t.allow(k);
  leaves(*t.raw(), "", &items);
  std::vector<std::string> out;
  for (const auto& [key, node] : items) out.push_back(key + "=" + value_text(ctx, *node, section, key));
  return out;
}

void read_threshold(const TomlParams& top, const CaseContext& ctx, Study* s) {
  if (top.has("threshold")) {
    const TomlParams t = top.child("threshold");
    ThresholdSpec& th = s->threshold;
    th.present = true;
    const std::vector<double> range = t.numbers("range");
    if (range.size() != 2 || !(range[0] < range[1]) || !std::isfinite(range[0]) ||
        !std::isfinite(range[1]))
      throw t.error("range", "expected [lo, hi] with lo < hi");
    th.lo = range[0];
    th.hi = range[1];
    th.tolerance = t.number("tolerance");
    if (!(th.tolerance > 0.0)) throw t.error("tolerance", "must be > 0");
    th.metric = t.string("metric");
    bool found = false;
    for (const auto& m : s->metrics) found = found || m.name == th.metric;
    if (!found) throw t.error("metric", "not the name of a [[metric]]");
    if (t.has("above") == t.has("below"))
      throw t.table_error("give one criterion: above = LEVEL (metric > LEVEL) or below = LEVEL");
    th.above = t.has("above");
    th.level = t.number(th.above ? "above" : "below");
    const std::string better = t.string_or("better", "higher");
    if (better != "higher" && better != "lower") throw t.error("better", "expected \"higher\" or \"lower\"");
    th.higher_is_better = better == "higher";
    t.check_unknown();
  }
  if (top.has("design")) {
    for (const TomlParams& d : top.children("design")) {
      StudyDesign design;
      design.name = d.string("name");
      if (design.name.empty() || design.name.find_first_of("/,\"\n ") != std::string::npos)
        throw d.error("name", "expected a non-empty name without '/', ',', quotes or spaces");
      for (const auto& other : s->designs)
        if (other.name == design.name) throw d.error("name", "two designs have this name");
      if (d.has("set")) design.sets = set_texts(d.child("set"), ctx, "[[design]] set");
      d.check_unknown();
      s->designs.push_back(std::move(design));
    }
  }
}

}  // namespace

std::string toml_float_text(double x) {
  char buf[64];
  auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), x);
  std::string s(buf, end);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // n: nan, inf
  return s;
}

std::pair<size_t, size_t> parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  size_t k = 0, n = 0;
  bool ok = slash != std::string::npos;
  if (ok) {
    auto r1 = std::from_chars(text.data(), text.data() + slash, k);
    auto r2 = std::from_chars(text.data() + slash + 1, text.data() + text.size(), n);
    ok = r1.ec == std::errc() && r1.ptr == text.data() + slash && r2.ec == std::errc() &&
         r2.ptr == text.data() + text.size() && n >= 1 && k >= 1 && k <= n;
  }
  if (!ok) throw InputError("--shard " + text + ": expected K/N with 1 <= K <= N (e.g. 2/4)");
  return {k, n};
}

std::filesystem::path Study::case_dir(const StudyCase& c) const { return output / "cases" / c.id; }

std::vector<std::string> Study::case_sets(const StudyCase& c) const {
  std::vector<std::string> out = sets;
  for (size_t k = 0; k < keys.size(); ++k) out.push_back(keys[k] + "=" + c.values[k]);
  return out;
}

Study read_study_text(const std::string& text, const std::filesystem::path& file,
                      const std::filesystem::path& output) {
  CaseContext ctx;
  ctx.file = file.string();
  ctx.base = std::filesystem::absolute(file).parent_path();
  toml::table root;
  try {
    root = toml::parse(std::string_view(text), std::string_view(file.string()));
  } catch (const toml::parse_error& e) {
    throw InputError(detail::location(ctx, e.source()) + ": TOML syntax error: " +
                     std::string(e.description()));
  }
  const TomlParams top(&root, "", "", &ctx);
  Study s;
  s.file = file;
  s.title = top.string_or("title", "");
  s.base_case = std::filesystem::absolute(top.path("case")).lexically_normal();
  const std::string program = top.string_or("program", "rubtm");
  if (program != "rubtm" && program != "rubhb")
    throw top.error("program", "expected \"rubtm\" or \"rubhb\"");
  s.program = program == "rubtm" ? StudyProgram::rubtm : StudyProgram::rubhb;
  top.allow("output");
  if (!output.empty()) s.output = std::filesystem::absolute(output).lexically_normal();
  else if (top.has("output")) s.output = std::filesystem::absolute(top.path("output")).lexically_normal();
  else s.output = (ctx.base / "out" / file.stem()).lexically_normal();
  s.hdf5 = top.string_or("hdf5", "none");
  if (s.hdf5 != "none" && s.hdf5 != "both" && s.hdf5 != "only")
    throw top.error("hdf5", "expected \"none\", \"both\" (results.h5 next to the CSV tables) or \"only\"");
  if (top.has("set")) s.sets = set_texts(top.child("set"), ctx, "set");
  if (top.has("unset")) s.unsets = top.strings("unset");

  const int designs = int(top.has("grid")) + int(top.has("list")) + int(top.has("sample"));
  if (designs > 1) throw top.table_error("give one of [grid], [list] and [sample], not several");
  if (top.has("grid")) read_grid(top.child("grid"), ctx, &s);
  else if (top.has("list")) read_list(top.child("list"), ctx, &s);
  else if (top.has("sample")) read_sample(top.child("sample"), ctx, &s);
  read_metrics(top, &s);
  read_threshold(top, ctx, &s);
  top.check_unknown();
  if (s.cases.empty() && !s.threshold.present)
    throw top.table_error("no cases: give [grid], [list] or [sample] (or [threshold] for --find-threshold)");
  const size_t width = std::max<size_t>(4, std::to_string(s.cases.size()).size());
  for (size_t i = 0; i < s.cases.size(); ++i) {
    s.cases[i].index = i;
    std::string id = std::to_string(i + 1);
    s.cases[i].id = std::string(width - id.size(), '0') + id;
  }
  return s;
}

Study read_study(const std::filesystem::path& file, const std::filesystem::path& output) {
  std::ifstream in(file, std::ios::binary);
  if (!in || std::filesystem::is_directory(file))
    throw InputError(file.string() + ": cannot open the study file");
  check_input_file(file, kMaxCaseFileBytes, "study file");
  std::ostringstream text;
  text << in.rdbuf();
  return read_study_text(text.str(), file, output);
}

}  // namespace rub
