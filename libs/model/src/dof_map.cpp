#include "rub/model/dof_map.hpp"

#include <array>

#include "rub/model/error.hpp"

namespace rub {

std::string_view partition_name(Partition p) {
  switch (p) {
    case Partition::rotor: return "rotor";
    case Partition::casing: return "casing";
    case Partition::blade: return "blade";
    case Partition::other: return "other";
  }
  return "other";
}

std::optional<Partition> parse_partition(std::string_view text, int* blade) {
  if (blade) *blade = -1;
  if (text == "rotor") return Partition::rotor;
  if (text == "casing") return Partition::casing;
  if (text == "other" || text.empty()) return Partition::other;
  if (text.substr(0, 5) == "blade") {
    std::string_view rest = text.substr(5);
    if (!rest.empty() && (rest[0] == '_' || rest[0] == '-')) rest.remove_prefix(1);
    int k = 0;
    for (char c : rest) {
      if (c < '0' || c > '9') return std::nullopt;
      k = 10 * k + (c - '0');
    }
    if (blade) *blade = rest.empty() ? 0 : k;
    return Partition::blade;
  }
  return std::nullopt;
}

std::optional<DofInfo> parse_dof_label(std::string_view label) {
  static constexpr std::array<std::string_view, 6> kComponents = {"x", "y", "z", "rx", "ry", "rz"};
  const auto dot = label.rfind('.');
  if (dot == std::string_view::npos) {
    // Generalised coordinate: q followed by digits.
    if (label.size() < 2 || label[0] != 'q') return std::nullopt;
    for (char c : label.substr(1))
      if (c < '0' || c > '9') return std::nullopt;
    return DofInfo{std::string(label), "", Partition::other, -1};
  }
  const std::string_view node = label.substr(0, dot);
  const std::string_view comp = label.substr(dot + 1);
  if (node.empty()) return std::nullopt;
  for (auto c : kComponents)
    if (c == comp) return DofInfo{std::string(node), std::string(comp), Partition::other, -1};
  return std::nullopt;
}

DofMap::DofMap(std::vector<DofInfo> dofs, const std::string& source) : dofs_(std::move(dofs)) {
  for (Index i = 0; i < size(); ++i) {
    std::string l = label(i);
    if (!by_label_.emplace(l, i).second)
      throw InputError(source + ": DOF '" + l + "' appears twice (rows " +
                       std::to_string(by_label_.at(l) + 1) + " and " + std::to_string(i + 1) + ")");
  }
}

std::string DofMap::label(Index i) const {
  const DofInfo& d = (*this)[i];
  return d.component.empty() ? d.node : d.node + "." + d.component;
}

std::optional<Index> DofMap::find(std::string_view label) const {
  auto it = by_label_.find(label);
  if (it == by_label_.end()) return std::nullopt;
  return it->second;
}

std::optional<Index> DofMap::find(std::string_view node, std::string_view component) const {
  if (component.empty()) return find(node);
  std::string l(node);
  l += '.';
  l += component;
  return find(l);
}

bool DofMap::has_node(std::string_view node) const {
  for (const auto& d : dofs_)
    if (d.node == node) return true;
  return false;
}

}  // namespace rub
