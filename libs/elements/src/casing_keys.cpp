#include "casing_keys.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rub::detail {
namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}  // namespace

std::vector<KeyDeclaration> with_casing_keys(std::vector<KeyDeclaration> before,
                                             const std::string& ring_constraint,
                                             std::vector<KeyDeclaration> after) {
  std::vector<KeyDeclaration> casing = {{.name = "profile",
           .kind = KeyKind::table,
           .fallback = decl::absent("none: uniform clearance"),
           .meaning = "one casing profile { kind = ..., ... } at the contact angle",
           .items = &casing_profile_declaration()},
          {.name = "profiles",
           .kind = KeyKind::tables,
           .fallback = decl::absent("none"),
           .meaning = "several casing profiles, their reductions added",
           .items = &casing_profile_declaration()},
          {.name = "ring_nodes",
           .kind = KeyKind::nodes,
           .fallback = decl::absent("none: rigid casing"),
           .constraint = ring_constraint,
           .meaning = "flexible casing ring: radial displacement at the contact angle by linear "
                      "interpolation"},
          {.name = "ring_angles",
           .kind = KeyKind::numbers,
           .fallback = decl::absent("evenly spaced from ring_start"),
           .unit = "rad",
           .range = decl::finite(),
           .constraint = "one per ring node, distinct",
           .meaning = "angle of each ring node"},
          {.name = "ring_start",
           .kind = KeyKind::number,
           .fallback = decl::value(0.0, "0 (with ring_nodes)"),
           .unit = "rad",
           .range = decl::finite(),
           .meaning = "angle of the first ring node when evenly spaced"}};
  before.insert(before.end(), casing.begin(), casing.end());
  before.insert(before.end(), after.begin(), after.end());
  return before;
}

CasingKeys read_casing_keys(const DeclaredParams& p) {
  CasingKeys c;
  if (p.has("profile") && p.has("profiles"))
    throw p.error("profiles", "give either profile or profiles");
  if (p.has("profile")) c.profiles.push_back(read_casing_profile(p.table("profile")));
  if (p.has("profiles"))
    for (const auto& t : p.tables("profiles")) c.profiles.push_back(read_casing_profile(t));
  if (!p.has("ring_nodes")) return c;
  c.ring_nodes = p.nodes("ring_nodes");
  const size_t n = c.ring_nodes.size();
  if (n < 3) throw p.error("ring_nodes", "a ring needs at least 3 nodes");
  if (p.has("ring_angles")) {
    if (p.has("ring_start")) throw p.error("ring_start", "give either ring_angles or ring_start");
    c.ring_angles = p.numbers("ring_angles");
    if (c.ring_angles.size() != n) throw p.error("ring_angles", "needs one angle per ring node");
  } else {
    const double start = p.number("ring_start");
    for (size_t i = 0; i < n; ++i)
      c.ring_angles.push_back(start + kTwoPi * static_cast<double>(i) / static_cast<double>(n));
  }
  std::vector<double> wrapped;
  for (double a : c.ring_angles) wrapped.push_back(std::fmod(std::fmod(a, kTwoPi) + kTwoPi, kTwoPi));
  std::sort(wrapped.begin(), wrapped.end());
  for (size_t i = 0; i < n; ++i) {
    const double next = i + 1 < n ? wrapped[i + 1] : wrapped[0] + kTwoPi;
    if (!(next - wrapped[i] > 1e-9)) throw p.error("ring_angles", "two ring nodes share an angle");
  }
  return c;
}

}  // namespace rub::detail
