#include "rub/elements/factory.hpp"

namespace rub {

std::unique_ptr<Element> make_element(const Params& params, const LinearModel&) {
  const std::string type = params.string("type");
  throw params.error("type", "unknown element type '" + type + "'");
}

std::vector<std::unique_ptr<Element>> make_damping(const Params& damping, const LinearModel&) {
  if (damping.has("rayleigh") || damping.has("modal"))
    throw damping.error(damping.has("rayleigh") ? "rayleigh" : "modal", "damping is not available yet");
  return {};
}

std::vector<std::string> element_types() { return {}; }

}  // namespace rub
