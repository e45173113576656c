// The element registry: one line per element type. Each type's declaration
// (keys, docs and builder) lives in the type's own .cpp, as
//   const ElementDeclaration& <type>_declaration();
// To register a new type, add one RUB_ELEMENT(<type>) line below (sorted).

#include "rub/elements/factory.hpp"

#include <algorithm>

namespace rub {

#define RUB_ELEMENT_TYPES(RUB_ELEMENT) \
  RUB_ELEMENT(annular_snub)            \
  RUB_ELEMENT(centreline_snub)         \
  RUB_ELEMENT(cubic_spring)            \
  RUB_ELEMENT(dashpot)                 \
  RUB_ELEMENT(gap_spring)              \
  RUB_ELEMENT(gyroscopic)              \
  RUB_ELEMENT(harmonic_force)          \
  RUB_ELEMENT(table_force)             \
  RUB_ELEMENT(tip_contact)             \
  RUB_ELEMENT(unbalance)

#define RUB_DECLARE_ELEMENT(type) const ElementDeclaration& type##_declaration();
RUB_ELEMENT_TYPES(RUB_DECLARE_ELEMENT)
#undef RUB_DECLARE_ELEMENT

const std::vector<const ElementDeclaration*>& element_declarations() {
#define RUB_LIST_ELEMENT(type) &type##_declaration(),
  static const std::vector<const ElementDeclaration*> all = [] {
    std::vector<const ElementDeclaration*> v{RUB_ELEMENT_TYPES(RUB_LIST_ELEMENT)};
    std::sort(v.begin(), v.end(), [](auto* a, auto* b) { return a->type() < b->type(); });
    for (size_t i = 1; i < v.size(); ++i)
      RUB_DEMAND(v[i - 1]->type() != v[i]->type(), "two element types share a name");
    for (auto* d : v) RUB_DEMAND(d->build != nullptr, "an element declaration has no builder");
    return v;
  }();
#undef RUB_LIST_ELEMENT
  return all;
}

#undef RUB_ELEMENT_TYPES

const ElementDeclaration* find_element_declaration(std::string_view type) {
  for (const auto* d : element_declarations())
    if (d->type() == type) return d;
  return nullptr;
}

std::vector<std::string> element_types() {
  std::vector<std::string> out;
  for (const auto* d : element_declarations()) out.push_back(d->type());
  return out;
}

std::unique_ptr<Element> make_element(const Params& params, const LinearModel& model) {
  const std::string type = params.string("type");
  if (const ElementDeclaration* d = find_element_declaration(type))
    return d->build(DeclaredParams(params, d->table, &model));
  std::string known;
  for (const auto& t : element_types()) known += (known.empty() ? "" : ", ") + t;
  throw params.error("type", "unknown element type (known: " + known + ")");
}

}  // namespace rub
