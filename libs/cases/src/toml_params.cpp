#include "toml_params.hpp"

#include "toml_writer.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace rub::detail {

std::string format_value(const toml::node& node) {
  std::string text = toml_value_text(node);
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date/time";
  }
}

std::string location(const CaseContext& ctx, const toml::source_region& source) {
  if (source.begin.line == 0) return ctx.file;
  return ctx.file + ":" + std::to_string(source.begin.line) + ":" +
         std::to_string(source.begin.column);
}

TomlParams::TomlParams(toml::table* table, std::string where, std::string path,
                       const CaseContext* ctx)
    : state_(std::make_shared<State>()), where_(std::move(where)), path_(std::move(path)),
      ctx_(ctx) {
  state_->table = table;
}

std::string TomlParams::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void TomlParams::allow(std::string_view key) const { state_->asked.emplace(key); }

bool TomlParams::has(std::string_view key) const {
  allow(key);
  return state_->table->contains(key);
}

const toml::node* TomlParams::node(std::string_view key) const {
  allow(key);
  return state_->table->get(key);
}

std::vector<std::string> TomlParams::keys() const {
  std::vector<std::string> out;
  for (auto&& [k, v] : *state_->table) out.emplace_back(k.str());
  return out;
}

std::string TomlParams::locate_table() const {
  auto it = ctx_->overrides.find(path_);
  if (state_->table->source().begin.line == 0 && it != ctx_->overrides.end())
    return ctx_->file + ": " + it->second;
  return location(*ctx_, state_->table->source());
}

std::string TomlParams::locate(std::string_view key) const {
  // A value given (or replaced) by --set or -o: name the override.
  const std::string full = key_path(key);
  for (const auto& [p, text] : ctx_->overrides)
    if (p == full || full.rfind(p + ".", 0) == 0) return ctx_->file + ": " + text;
  auto it = state_->table->find(key);
  if (it != state_->table->end()) {
    if (it->first.source().begin.line > 0) return location(*ctx_, it->first.source());
    if (it->second.source().begin.line > 0) return location(*ctx_, it->second.source());
  }
  return locate_table();
}

InputError TomlParams::error(std::string_view key, std::string_view what) const {
  std::string message = locate(key) + ": ";
  if (!where_.empty()) message += where_ + " ";
  message += std::string(key);
  if (auto n = state_->table->get(key); n && !n->is_table()) message += " = " + format_value(*n);
  message += ": ";
  message += what;
  return InputError(message);
}

InputError TomlParams::table_error(std::string_view what) const {
  std::string message = locate_table() + ": ";
  if (!where_.empty()) message += where_ + ": ";
  message += what;
  return InputError(message);
}

const toml::node& TomlParams::require(std::string_view key) const {
  const toml::node* n = node(key);
  if (!n) throw error(key, "missing (required here)");
  return *n;
}

double TomlParams::number(std::string_view key) const {
  const toml::node& n = require(key);
  if (auto v = n.as_floating_point()) return v->get();
  if (auto v = n.as_integer()) return static_cast<double>(v->get());
  throw error(key, "expected a number, got " + type_name(n));
}

long TomlParams::integer(std::string_view key) const {
  const toml::node& n = require(key);
  if (auto v = n.as_integer()) return static_cast<long>(v->get());
  if (auto v = n.as_floating_point()) {
    const double x = v->get();
    if (std::isfinite(x) && x == std::floor(x) && std::abs(x) < 9e15) return static_cast<long>(x);
  }
  throw error(key, "expected an integer, got " + type_name(n));
}

bool TomlParams::boolean(std::string_view key) const {
  const toml::node& n = require(key);
  if (auto v = n.as_boolean()) return v->get();
  throw error(key, "expected true or false, got " + type_name(n));
}

std::string TomlParams::string(std::string_view key) const {
  const toml::node& n = require(key);
  if (auto v = n.as_string()) return v->get();
  throw error(key, "expected a string, got " + type_name(n));
}

std::vector<double> TomlParams::numbers(std::string_view key) const {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (!a) {
    if (n.is_number()) return {number(key)};
    throw error(key, "expected an array of numbers, got " + type_name(n));
  }
  std::vector<double> out;
  for (size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    if (auto v = e.as_floating_point()) out.push_back(v->get());
    else if (auto w = e.as_integer()) out.push_back(static_cast<double>(w->get()));
    else
      throw error(key, "entry " + std::to_string(i + 1) + " is " + type_name(e) +
                           ": expected a number");
  }
  return out;
}

std::vector<std::string> TomlParams::strings(std::string_view key) const {
  const toml::node& n = require(key);
  if (n.is_string()) return {string(key)};
  const toml::array* a = n.as_array();
  if (!a) throw error(key, "expected an array of strings, got " + type_name(n));
  std::vector<std::string> out;
  for (size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    if (auto v = e.as_string()) out.push_back(v->get());
    else
      throw error(key, "entry " + std::to_string(i + 1) + " is " + type_name(e) +
                           ": expected a string");
  }
  return out;
}

TomlParams TomlParams::child(std::string_view key) const {
  toml::node* n = state_->table->get(key);
  allow(key);
  if (!n) throw error(key, "missing (required here)");
  toml::table* t = n->as_table();
  if (!t) throw error(key, "expected a table, got " + type_name(*n));
  std::string where = where_;
  if (where.empty()) {
    where.append("[").append(key).append("]");
  } else {
    where.append(".").append(key);
  }
  TomlParams c(t, where, key_path(key), ctx_);
  state_->children.push_back(c);
  return c;
}

std::vector<TomlParams> TomlParams::children(std::string_view key) const {
  toml::node* n = state_->table->get(key);
  allow(key);
  if (!n) throw error(key, "missing (required here)");
  toml::array* a = n->as_array();
  if (!a) {
    if (n->is_table()) return {child(key)};
    throw error(key, "expected an array of tables, got " + type_name(*n));
  }
  std::vector<TomlParams> out;
  for (size_t i = 0; i < a->size(); ++i) {
    toml::table* t = a->get(i)->as_table();
    if (!t)
      throw error(key, "entry " + std::to_string(i + 1) + " is " + type_name(*a->get(i)) +
                           ": expected a table");
    const std::string n1 = std::to_string(i + 1);
    std::string where = where_;
    if (where.empty()) {
      where.append("[").append(key).append(" ").append(n1).append("]");
    } else {
      where.append(".").append(key).append("[").append(n1).append("]");
    }
    TomlParams c(t, where, key_path(key) + "." + n1, ctx_);
    state_->children.push_back(c);
    out.push_back(c);
  }
  return out;
}

std::unique_ptr<Params> TomlParams::table(std::string_view key) const {
  return std::make_unique<TomlParams>(child(key));
}

std::vector<std::unique_ptr<Params>> TomlParams::tables(std::string_view key) const {
  std::vector<std::unique_ptr<Params>> out;
  for (auto& c : children(key)) out.push_back(std::make_unique<TomlParams>(c));
  return out;
}

std::filesystem::path TomlParams::path(std::string_view key) const {
  const std::filesystem::path p(string(key));
  std::filesystem::path full = p.is_absolute() ? p : ctx_->base / p;
  full = full.lexically_normal();
  state_->paths.emplace_back(std::string(key), full.string());
  return full;
}

void TomlParams::used_default(std::string_view key, const Value& value) const {
  allow(key);
  state_->defaults.emplace_back(std::string(key), value);
}

void TomlParams::check_unknown() const {
  for (auto&& [k, v] : *state_->table) {
    if (state_->asked.count(k.str())) continue;
    std::string allowed;
    for (const auto& a : state_->asked) allowed += (allowed.empty() ? "" : ", ") + a;
    std::string message = locate(k.str()) + ": ";
    message += where_.empty() ? "unknown top-level key '" : where_ + " unknown key '";
    message += std::string(k.str()) + "'; allowed here: " + (allowed.empty() ? "none" : allowed);
    throw InputError(message);
  }
  for (const auto& c : state_->children) c.check_unknown();
}

void TomlParams::finalize() const {
  toml::table& t = *state_->table;
  for (const auto& entry : state_->defaults) {
    // A named reference, not a structured binding: clang 14 (Debian 12's, the fuzz build)
    // cannot capture structured bindings in a lambda.
    const auto& key = entry.first;
    if (t.contains(key)) continue;
    std::visit(
        [&t, &key](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, long>) t.insert(key, static_cast<int64_t>(x));
          else t.insert(key, x);
        },
        entry.second);
  }
  for (const auto& [key, p] : state_->paths) t.insert_or_assign(key, p);
  for (const auto& c : state_->children) c.finalize();
}

}  // namespace rub::detail
