// DOF-map CSV reader: header `index,node,component,partition`, one row per
// matrix row, index 1-based and each of 1..n exactly once.
#include <map>
#include <string>
#include <vector>

#include "rub/model/error.hpp"
#include "rub/model/readers.hpp"
#include "text_input.hpp"

namespace rub {
namespace {

using detail::quote_token;

constexpr const char* kHeader = "index,node,component,partition";

// "x".."rz", NASTRAN's 1..6, or empty / "q" / "0" for a generalised coordinate ("").
std::optional<std::string> normal_component(std::string_view text) {
  static constexpr const char* kNames[] = {"x", "y", "z", "rx", "ry", "rz"};
  const std::string c = detail::to_lower(text);
  if (c.empty() || c == "q" || c == "0") return std::string();
  for (int k = 0; k < 6; ++k)
    if (c == kNames[k] || c == std::to_string(k + 1)) return std::string(kNames[k]);
  return std::nullopt;
}

}  // namespace

DofMap read_dof_csv(const std::filesystem::path& path) {
  const std::string file = path.string();
  bool unterminated = false;
  const std::vector<std::string> lines =
      detail::read_lines(path, &unterminated, kMaxTableFileBytes, "DOF-map CSV");
  if (unterminated && !detail::trim(lines.back()).empty() &&
      detail::trim(lines.back()).front() != '#')
    detail::fail_unterminated(file, lines.size());
  struct Row {
    long long index;
    DofInfo info;
    long line;
  };
  std::vector<Row> rows;
  bool header_seen = false;
  for (size_t i = 0; i < lines.size(); ++i) {
    const long line = static_cast<long>(i) + 1;
    const std::string_view text = detail::trim(lines[i]);
    if (text.empty() || text.front() == '#') continue;
    std::vector<std::string_view> fields = detail::split_char(text, ',');
    for (auto& f : fields) {
      f = detail::trim(f);
      if (f.size() >= 2 && f.front() == '"' && f.back() == '"') f = f.substr(1, f.size() - 2);
    }
    if (!header_seen) {
      std::string got;
      for (size_t k = 0; k < fields.size(); ++k) {
        if (k) got += ',';
        got += detail::to_lower(fields[k]);
      }
      if (got != kHeader)
        throw input_error(file, line,
                          "header " + quote_token(text) + ": expected '" + kHeader + "'");
      header_seen = true;
      continue;
    }
    if (fields.size() != 4)
      throw input_error(
          file, line,
          "row has " + std::to_string(fields.size()) + " fields: expected 4 (" + kHeader + ")");
    const auto index = detail::parse_integer(fields[0]);
    if (!index || *index < 1)
      throw input_error(file, line,
                        "index " + quote_token(fields[0]) +
                            ": expected the 1-based matrix row (an integer >= 1)");
    const std::string_view node = fields[1];
    if (node.empty()) throw input_error(file, line, "node is empty: expected a node id");
    for (char c : node)
      if (c == ' ' || c == '\t')
        throw input_error(file, line, "node " + quote_token(node) + ": must not contain blanks");
    const auto component = normal_component(fields[2]);
    if (!component)
      throw input_error(file, line,
                        "component " + quote_token(fields[2]) +
                            ": expected x, y, z, rx, ry, rz (or 1..6), or empty/q "
                            "for a generalised coordinate");
    const std::string label =
        component->empty() ? std::string(node) : std::string(node) + "." + *component;
    auto info = parse_dof_label(label);
    if (!info)
      throw input_error(file, line,
                        "DOF " + quote_token(label) +
                            ": a generalised coordinate's node must be q<number>, "
                            "e.g. q3");
    int blade = -1;
    const auto partition = parse_partition(detail::to_lower(fields[3]), &blade);
    if (!partition)
      throw input_error(
          file, line,
          "partition " + quote_token(fields[3]) + ": expected rotor, casing, blade<k> or other");
    info->partition = *partition;
    info->blade = blade;
    rows.push_back({*index, std::move(*info), line});
  }
  if (!header_seen)
    throw input_error(file, 1,
                      std::string("the file is empty: expected the header '") + kHeader +
                          "' and one row per DOF");
  if (rows.empty())
    throw input_error(file, static_cast<long>(lines.size()), "no DOF rows after the header");

  const auto n = static_cast<long long>(rows.size());
  std::vector<const Row*> by_index(rows.size(), nullptr);
  std::map<std::string, const Row*> by_label;
  for (const Row& r : rows) {
    if (r.index > n)
      throw input_error(file, r.line,
                        "index " + std::to_string(r.index) + " out of range: the file has " +
                            std::to_string(n) + " DOF rows, so index must be 1.." +
                            std::to_string(n));
    const Row*& slot = by_index[static_cast<size_t>(r.index - 1)];
    if (slot)
      throw input_error(file, r.line,
                        "index " + std::to_string(r.index) + " appears twice (first on line " +
                            std::to_string(slot->line) + ")");
    slot = &r;
    const std::string label =
        r.info.component.empty() ? r.info.node : r.info.node + "." + r.info.component;
    const auto [it, inserted] = by_label.emplace(label, &r);
    if (!inserted)
      throw input_error(file, r.line,
                        "DOF '" + label + "' appears twice (first on line " +
                            std::to_string(it->second->line) + ")");
  }
  std::vector<DofInfo> dofs;
  dofs.reserve(rows.size());
  for (const Row* r : by_index) dofs.push_back(r->info);
  return DofMap(std::move(dofs), file);
}

}  // namespace rub
