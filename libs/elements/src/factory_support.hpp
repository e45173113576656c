#pragma once
// Private helpers of the factories: typed, checked reads of case-file keys whose
// errors come from Params::error (file, line, table position, key).

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "rub/elements/params.hpp"
#include "rub/elements/textbook.hpp"
#include "rub/model/linear_model.hpp"

namespace rub::detail {

inline double finite_number(const Params& p, const std::string& key) {
  const double x = p.number(key);
  if (!std::isfinite(x)) throw p.error(key, "must be finite");
  return x;
}
inline double finite_number_or(const Params& p, const std::string& key, double fallback) {
  return p.has(key) ? finite_number(p, key) : p.number_or(key, fallback);
}
inline double positive_number(const Params& p, const std::string& key) {
  const double x = p.number(key);
  if (!(x > 0.0) || !std::isfinite(x)) throw p.error(key, "must be > 0");
  return x;
}
inline double non_negative_number(const Params& p, const std::string& key) {
  const double x = p.number(key);
  if (!(x >= 0.0) || !std::isfinite(x)) throw p.error(key, "must be >= 0");
  return x;
}
inline double non_negative_or(const Params& p, const std::string& key, double fallback) {
  return p.has(key) ? non_negative_number(p, key) : p.number_or(key, fallback);
}

// A node id written as a string ("disk") or an integer (1042).
inline std::string node_id(const Params& p, const std::string& key) {
  try {
    return p.string(key);
  } catch (const InputError&) {
  }
  try {
    return std::to_string(p.integer(key));
  } catch (const InputError&) {
  }
  throw p.error(key, "must be a node id (a string or an integer)");
}

// A list of node ids (strings or integers).
inline std::vector<std::string> node_ids(const Params& p, const std::string& key) {
  try {
    return p.strings(key);
  } catch (const InputError&) {
  }
  std::vector<double> numbers;
  try {
    numbers = p.numbers(key);
  } catch (const InputError&) {
    throw p.error(key, "must be an array of node ids (strings or integers)");
  }
  std::vector<std::string> out;
  for (double x : numbers) {
    if (x != std::floor(x)) throw p.error(key, "node ids must be integers or strings");
    out.push_back(std::to_string(static_cast<long long>(x)));
  }
  return out;
}

// The model row of `node`.`component`, or an error naming the key.
inline Index node_row(const Params& p, const LinearModel& model, const std::string& key,
                      const std::string& node, const std::string& component) {
  if (auto row = model.dofs().find(node, component)) return *row;
  if (!model.dofs().has_node(node)) throw p.error(key, "node '" + node + "' is not in the model");
  throw p.error(key, "node '" + node + "' has no " + component + " DOF in the model");
}

// The model row of a DOF label ("disk.x", "q3"), or an error naming the key.
inline Index label_row(const Params& p, const LinearModel& model, const std::string& key,
                       const std::string& label) {
  if (auto row = model.dofs().find(label)) return *row;
  throw p.error(key, "DOF '" + label + "' is not in the model");
}

// `dof = "a"` (to ground) or `dofs = ["a", "b"]` (between two; "ground" allowed).
inline std::pair<Index, Index> dof_pair(const Params& p, const LinearModel& model) {
  const bool one = p.has("dof"), two = p.has("dofs");
  if (one == two) throw p.error(one ? "dofs" : "dof", "give either dof or dofs = [a, b]");
  if (one) return {label_row(p, model, "dof", p.string("dof")), kGround};
  const auto labels = p.strings("dofs");
  if (labels.size() != 2) throw p.error("dofs", "must name two DOFs");
  const Index a = label_row(p, model, "dofs", labels[0]);
  const Index b = labels[1] == "ground" ? kGround : label_row(p, model, "dofs", labels[1]);
  if (a == b) throw p.error("dofs", "must name two different DOFs");
  return {a, b};
}

}  // namespace rub::detail
