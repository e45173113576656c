#pragma once
// DofMap: names each row of a reduced model.
//
// A DOF is a node id and a component (x y z rx ry rz) -- label "node.component",
// e.g. "disk.x" or "1042.rz" -- or a generalised coordinate, label "q1", "q2", ...
// Each DOF belongs to a partition: rotor, casing, blade k, or other. The map is
// immutable once built; lookups by label or (node, component) are O(log n).

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rub {

using Index = Eigen::Index;

enum class Partition { rotor, casing, blade, other };

// "rotor" | "casing" | "blade" | "other" (blade k is "blade" with DofInfo::blade = k).
std::string_view partition_name(Partition p);
// Parses "rotor", "casing", "other", "blade", "blade3" / "blade_3" (sets *blade).
std::optional<Partition> parse_partition(std::string_view text, int* blade);

struct DofInfo {
  std::string node;       // node id; for a generalised coordinate the whole label ("q3")
  std::string component;  // "x" "y" "z" "rx" "ry" "rz"; empty for a generalised coordinate
  Partition partition = Partition::other;
  int blade = -1;         // blade number for Partition::blade, else -1
};

// Splits a label into node and component: "disk.x" -> {"disk", "x"}, "q3" -> {"q3", ""}.
// Returns nullopt when the label is malformed (empty node, unknown component).
std::optional<DofInfo> parse_dof_label(std::string_view label);

class DofMap {
 public:
  DofMap() = default;
  // Throws InputError on a duplicate label (source names where the map came from).
  explicit DofMap(std::vector<DofInfo> dofs, const std::string& source = "dof map");

  Index size() const { return static_cast<Index>(dofs_.size()); }
  const DofInfo& operator[](Index i) const { return dofs_[static_cast<size_t>(i)]; }
  const std::vector<DofInfo>& all() const { return dofs_; }

  // "disk.x" or "q3".
  std::string label(Index i) const;
  std::optional<Index> find(std::string_view label) const;
  std::optional<Index> find(std::string_view node, std::string_view component) const;
  bool has_node(std::string_view node) const;

 private:
  std::vector<DofInfo> dofs_;
  std::map<std::string, Index, std::less<>> by_label_;
};

}  // namespace rub
