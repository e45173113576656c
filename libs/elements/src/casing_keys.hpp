#pragma once
// The casing keys of the blade-casing elements (annular_snub and tip_contact):
// the rigid casing's profiles (`profile` or `profiles`, casing_profile.hpp) and
// the flexible ring (`ring_nodes` with `ring_angles` or `ring_start`,
// casing_ring.hpp). One declaration and one reader serve both elements, so the
// keys, their checks and their documentation cannot drift apart.

#include <string>
#include <vector>

#include "rub/elements/casing_profile.hpp"
#include "rub/elements/element_declaration.hpp"

namespace rub::detail {

// An element's keys: `before`, the five casing keys (in documentation order),
// then `after`. ring_constraint: what the element asks of each ring node's DOFs
// (shown in the reference).
std::vector<KeyDeclaration> with_casing_keys(std::vector<KeyDeclaration> before,
                                             const std::string& ring_constraint,
                                             std::vector<KeyDeclaration> after = {});

struct CasingKeys {
  std::vector<CasingProfileParams> profiles;  // none: a uniform clearance
  std::vector<std::string> ring_nodes;        // none: a rigid casing
  std::vector<double> ring_angles;            // rad, one per ring node
};

// Reads and checks them (either profile or profiles; a ring of >= 3 nodes with
// either ring_angles, one per node and no two the same modulo 2 pi, or
// ring_start and even spacing), each error naming the file, line and key.
CasingKeys read_casing_keys(const DeclaredParams& p);

}  // namespace rub::detail
