// DeclaredParams: the checked reads of a table through its declaration.

#include "rub/elements/element_declaration.hpp"

#include <cmath>

#include "element_support.hpp"

namespace rub {

bool Range::contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (lo_open ? !(x > lo) : !(x >= lo)) return false;
  if (hi_open ? !(x < hi) : !(x <= hi)) return false;
  return true;
}

Range decl::at_least(double lo) {
  return {lo, std::numeric_limits<double>::infinity(), false, false,
          ">= " + detail::format_number(lo)};
}

const KeyDeclaration* TableDeclaration::find(std::string_view key) const {
  for (const auto& k : keys)
    if (k.name == key) return &k;
  return nullptr;
}

DeclaredParams::DeclaredParams(const Params& params, const TableDeclaration& declaration,
                               const LinearModel* model)
    : params_(&params), declaration_(&declaration), model_(model) {}

const KeyDeclaration& DeclaredParams::declared(std::string_view key,
                                               std::initializer_list<KeyKind> kinds) const {
  const KeyDeclaration* k = declaration_->find(key);
  RUB_DEMAND(k != nullptr, "a builder read a key its declaration does not name");
  bool kind_ok = false;
  for (KeyKind kind : kinds) kind_ok = kind_ok || k->kind == kind;
  RUB_DEMAND(kind_ok, "a builder read a key as another kind than declared");
  return *k;
}

const KeyDeclaration& DeclaredParams::declared(std::string_view key, KeyKind kind) const {
  return declared(key, {kind});
}

const LinearModel& DeclaredParams::model() const {
  RUB_DEMAND(model_ != nullptr, "this table is read without a model");
  return *model_;
}

bool DeclaredParams::has(std::string_view key) const {
  RUB_DEMAND(declaration_->find(key) != nullptr, "a builder asked for an undeclared key");
  return params_->has(key);
}

InputError DeclaredParams::error(std::string_view key, std::string_view what) const {
  return params_->error(key, what);
}

double DeclaredParams::checked(const KeyDeclaration& k, double x) const {
  if (k.range && !k.range->contains(x)) throw error(k.name, "must be " + k.range->describe());
  return x;
}

double DeclaredParams::number(std::string_view key) const {
  const KeyDeclaration& k = declared(key, KeyKind::number);
  if (!params_->has(key) && k.fallback.kind == KeyDefault::Kind::value)
    return params_->number_or(key, std::get<double>(k.fallback.value));
  return checked(k, params_->number(key));
}

long DeclaredParams::integer(std::string_view key) const {
  const KeyDeclaration& k = declared(key, KeyKind::integer);
  if (!params_->has(key) && k.fallback.kind == KeyDefault::Kind::value)
    return params_->integer_or(key, std::get<long>(k.fallback.value));
  const long x = params_->integer(key);
  if (k.range && !k.range->contains(static_cast<double>(x)))
    throw error(key, "must be " + k.range->describe());
  return x;
}

bool DeclaredParams::boolean(std::string_view key) const {
  const KeyDeclaration& k = declared(key, KeyKind::boolean);
  if (!params_->has(key) && k.fallback.kind == KeyDefault::Kind::value)
    return params_->boolean_or(key, std::get<bool>(k.fallback.value));
  return params_->boolean(key);
}

namespace {

// "a, b or c"
std::string one_of(const std::vector<std::string>& choices) {
  std::string out;
  for (size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) out += i + 1 == choices.size() ? " or " : ", ";
    out += choices[i];
  }
  return out;
}

}  // namespace

std::string DeclaredParams::string(std::string_view key) const {
  const KeyDeclaration& k = declared(key, KeyKind::string);
  if (!params_->has(key) && k.fallback.kind == KeyDefault::Kind::value)
    return params_->string_or(key, std::get<std::string>(k.fallback.value));
  std::string s = params_->string(key);
  if (!k.choices.empty()) {
    bool ok = false;
    for (const auto& c : k.choices) ok = ok || c == s;
    if (!ok) throw error(key, "must be " + one_of(k.choices));
  }
  return s;
}

std::vector<double> DeclaredParams::numbers(std::string_view key) const {
  const KeyDeclaration& k = declared(key, {KeyKind::numbers, KeyKind::number_or_numbers});
  std::vector<double> out;
  if (k.kind == KeyKind::number_or_numbers) {
    try {
      out = {params_->number(key)};
    } catch (const InputError&) {
      try {
        out = params_->numbers(key);
      } catch (const InputError&) {
        throw error(key, "must be a number or a list of numbers");
      }
    }
  } else {
    out = params_->numbers(key);
  }
  for (double x : out) checked(k, x);
  return out;
}

std::string DeclaredParams::node(std::string_view key) const {
  const KeyDeclaration& k = declared(key, KeyKind::node);
  if (!params_->has(key) && k.fallback.kind == KeyDefault::Kind::value)
    return params_->string_or(key, std::get<std::string>(k.fallback.value));
  try {
    return params_->string(key);
  } catch (const InputError&) {
  }
  try {
    return std::to_string(params_->integer(key));
  } catch (const InputError&) {
  }
  throw error(key, "must be a node id (a string or an integer)");
}

std::vector<std::string> DeclaredParams::nodes(std::string_view key) const {
  declared(key, KeyKind::nodes);
  try {
    return params_->strings(key);
  } catch (const InputError&) {
  }
  std::vector<double> numbers;
  try {
    numbers = params_->numbers(key);
  } catch (const InputError&) {
    throw error(key, "must be an array of node ids (strings or integers)");
  }
  std::vector<std::string> out;
  for (double x : numbers) {
    if (x != std::floor(x)) throw error(key, "node ids must be integers or strings");
    out.push_back(std::to_string(static_cast<long long>(x)));
  }
  return out;
}

std::vector<std::string> DeclaredParams::dof_labels(std::string_view key) const {
  declared(key, KeyKind::dofs);
  return params_->strings(key);
}

std::filesystem::path DeclaredParams::path(std::string_view key) const {
  declared(key, KeyKind::path);
  return params_->path(key);
}

DeclaredParams DeclaredParams::table(std::string_view key) const {
  const KeyDeclaration& k = declared(key, KeyKind::table);
  RUB_DEMAND(k.items != nullptr, "a table key declares its items");
  std::shared_ptr<const Params> t = params_->table(key);
  DeclaredParams out(*t, *k.items, model_);
  out.owned_ = std::move(t);
  return out;
}

std::vector<DeclaredParams> DeclaredParams::tables(std::string_view key) const {
  const KeyDeclaration& k = declared(key, KeyKind::tables);
  RUB_DEMAND(k.items != nullptr, "a tables key declares its items");
  std::vector<DeclaredParams> out;
  for (auto& t : params_->tables(key)) {
    std::shared_ptr<const Params> owned = std::move(t);
    DeclaredParams d(*owned, *k.items, model_);
    d.owned_ = std::move(owned);
    out.push_back(std::move(d));
  }
  return out;
}

Index DeclaredParams::label_row(std::string_view key, const std::string& label) const {
  if (auto row = model().dofs().find(label)) return *row;
  throw error(key, "DOF '" + label + "' is not in the model");
}

Index DeclaredParams::dof(std::string_view key) const {
  const KeyDeclaration& k = declared(key, KeyKind::dof);
  (void)k;
  return label_row(key, params_->string(key));
}

Index DeclaredParams::node_row(std::string_view key, const std::string& node,
                               const std::string& component) const {
  if (auto row = model().dofs().find(node, component)) return *row;
  if (!model().dofs().has_node(node)) throw error(key, "node '" + node + "' is not in the model");
  throw error(key, "node '" + node + "' has no " + component + " DOF in the model");
}

std::pair<Index, Index> DeclaredParams::dof_pair() const {
  const bool one = has("dof"), two = has("dofs");
  if (one == two) throw error(one ? "dofs" : "dof", "give either dof or dofs = [a, b]");
  if (one) return {dof("dof"), Index{-1}};
  const auto labels = dof_labels("dofs");
  if (labels.size() != 2) throw error("dofs", "must name two DOFs");
  const Index a = label_row("dofs", labels[0]);
  const Index b = labels[1] == "ground" ? Index{-1} : label_row("dofs", labels[1]);
  if (a == b) throw error("dofs", "must name two different DOFs");
  return {a, b};
}

}  // namespace rub
