#pragma once
// Element declarations: one per element type (and one per nested table, such as
// a casing profile, and one for [damping]) naming every key the type reads --
// its kind, default (or required), unit, constraint and one-line meaning -- and,
// for an element type, the builder that turns a checked table into an Element.
//
// The declaration is the single source of three things:
//   - reading and checking: a builder reads its keys through DeclaredParams,
//     which takes the kind, default and constraint from the declaration, so a
//     value out of range throws the Params::error of the key ("case.toml:12:1:
//     [element 3] clearance = -0.0001: must be >= 0"); the case loader still
//     reports keys nobody asked for;
//   - the documentation: the key tables of data/examples/README.md and
//     `rubtm --list-elements` are generated from the declarations
//     (element_reference.hpp), and a unit test fails when the README differs;
//   - the registry: make_element (factory.hpp) finds the type's builder.
//
// A builder asks only for declared keys (asking for an undeclared key, or with
// the wrong kind, is a bug: RUB_DEMAND). Rules between keys ("give either dof or
// dofs", "a ring needs at least 3 nodes") stay in the builder, written with
// DeclaredParams::error, and are stated in the declaration's `rules` for the docs.
//
// How to add an element type: see "Adding an element type" in the README.

#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "rub/elements/element.hpp"
#include "rub/elements/params.hpp"
#include "rub/model/linear_model.hpp"

namespace rub {

// What a key holds. The reader of each kind (DeclaredParams) and the "type"
// column of the docs follow from it.
enum class KeyKind {
  number,             // a real (an integer is accepted)
  integer,            // an integer
  boolean,            // true | false
  string,             // a string, optionally one of `choices`
  node,               // a node id: a string ("disk") or an integer (1042)
  nodes,              // an array of node ids
  dof,                // a DOF label ("disk.x", "q3")
  dofs,               // an array of DOF labels
  numbers,            // an array of numbers
  number_or_numbers,  // a number or an array of numbers
  path,               // a file name, relative to the case file
  table,              // an inline table whose keys are declared by `items`
  tables,             // an array of (inline) tables, each declared by `items`
};

// A key's default: required, a value written into the resolved case when the
// key is absent, or optional without a value (absent means something the
// builder decides, said by `text`, e.g. "none: rigid casing").
struct KeyDefault {
  enum class Kind { required, value, absent };
  Kind kind = Kind::required;
  Params::Value value{};
  std::string text{};  // docs: replaces the formatted value / says what absent means
};

// The values a number (or each entry of a list of numbers, or an integer) may
// take: finite and in [lo, hi] (ends open as flagged). `text` completes
// "must be ..." in the error and is the docs' constraint ("> 0", "in (0, 2 pi] rad");
// empty: any finite value ("finite").
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  std::string text{};
  bool contains(double x) const;
  std::string describe() const { return text.empty() ? "finite" : text; }
};

// Short spellings for declarations: .fallback = decl::value(0.0), .range = decl::positive().
namespace decl {
inline KeyDefault required() { return {}; }
inline KeyDefault value(Params::Value v, std::string text = "") {
  return {KeyDefault::Kind::value, std::move(v), std::move(text)};
}
inline KeyDefault value(const char* s, std::string text = "") {
  return value(Params::Value(std::string(s)), std::move(text));
}
inline KeyDefault absent(std::string what_it_means) {
  return {KeyDefault::Kind::absent, {}, std::move(what_it_means)};
}
inline Range finite() { return {}; }
inline Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false, "> 0"}; }
inline Range non_negative() {
  return {0.0, std::numeric_limits<double>::infinity(), false, false, ">= 0"};
}
Range at_least(double lo);  // [lo, inf), text ">= lo"
inline Range between(double lo, double hi, bool lo_open, bool hi_open, std::string text) {
  return {lo, hi, lo_open, hi_open, std::move(text)};
}
}  // namespace decl

struct TableDeclaration;

// One key of a table.
struct KeyDeclaration {
  std::string name;
  KeyKind kind = KeyKind::number;
  KeyDefault fallback{};
  std::string unit{};                 // "m", "N/m", "kg m^2"; empty: none
  std::optional<Range> range{};       // numbers and integers: checked on read
  std::vector<std::string> choices{}; // strings: the allowed values ("must be a, b or c")
  std::string constraint{};           // docs only: a constraint the builder checks ("x, y DOFs")
  std::string meaning{};              // one line
  const TableDeclaration* items = nullptr;  // table / tables: the keys of each entry
};

// The keys of one table (an element type, a nested table, [damping]).
struct TableDeclaration {
  std::string name;           // "annular_snub", "casing profile", "[damping]"
  std::string summary{};      // one line: what it is
  std::string header{};       // the public header holding its physics ("annular_snub.hpp")
  std::vector<KeyDeclaration> keys{};
  std::vector<std::string> rules{};  // docs: rules between keys the builder checks
  std::string probes{};       // docs: the probe names (element types)
  // Examples: the keys of a table as TOML lines (without `type`), shown in the
  // docs and loaded by a test against a model with a rotor node `disk` (x, y,
  // rx, ry), a casing node `casing` (x, y) and ring nodes `c1` .. `c4` (x, y);
  // together they use every declared key (of the nested tables too).
  std::vector<std::string> examples{};

  // The declaration of `key`, or null.
  const KeyDeclaration* find(std::string_view key) const;
};

class DeclaredParams;
// Builds the element from its checked table (params.model() is the model).
using ElementBuilder = std::unique_ptr<Element> (*)(const DeclaredParams& params);

// An element type: its keys and its builder (which fills the element's Params
// struct from the checked keys and calls its make_ function).
struct ElementDeclaration {
  TableDeclaration table;
  ElementBuilder build = nullptr;
  const std::string& type() const { return table.name; }
};

// A Params seen through its declaration: every read takes the key's kind,
// default and constraint from the declaration and throws the Params::error of
// the key on a bad value. `model` (may be null for tables that name no DOF) is
// where node ids and DOF labels are looked up.
class DeclaredParams {
 public:
  DeclaredParams(const Params& params, const TableDeclaration& declaration,
                 const LinearModel* model = nullptr);

  // Whether the key is in the table (it is then allowed, as Params::has).
  bool has(std::string_view key) const;

  // Readers by kind. When the key is absent: its declared default (recorded for
  // the resolved case through Params::used_default), or the Params error
  // "missing (required here)". Numbers are checked against the declared range.
  double number(std::string_view key) const;
  long integer(std::string_view key) const;
  bool boolean(std::string_view key) const;
  std::string string(std::string_view key) const;       // checked against the choices
  std::vector<double> numbers(std::string_view key) const;  // numbers, number_or_numbers
  std::string node(std::string_view key) const;         // "1042" for an integer id
  std::vector<std::string> nodes(std::string_view key) const;
  std::vector<std::string> dof_labels(std::string_view key) const;  // dofs
  std::filesystem::path path(std::string_view key) const;
  DeclaredParams table(std::string_view key) const;
  std::vector<DeclaredParams> tables(std::string_view key) const;

  // Model rows (need a model). dof(): the row of the label in a `dof` key;
  // node_row(): the row of node.component, the error naming `key`.
  Index dof(std::string_view key) const;
  Index label_row(std::string_view key, const std::string& label) const;
  Index node_row(std::string_view key, const std::string& node,
                 const std::string& component) const;
  // The pair convention of the two-DOF elements: `dof = "a"` (a to ground,
  // second = -1) or `dofs = ["a", "b"]` ("ground" allowed as b).
  std::pair<Index, Index> dof_pair() const;

  // An InputError for `key` (Params::error): "case.toml:12:1: [element 3] key = value: what".
  InputError error(std::string_view key, std::string_view what) const;
  std::string where() const { return params_->where(); }
  const Params& params() const { return *params_; }
  const TableDeclaration& declaration() const { return *declaration_; }
  const LinearModel& model() const;

 private:
  const KeyDeclaration& declared(std::string_view key, KeyKind kind) const;
  const KeyDeclaration& declared(std::string_view key, std::initializer_list<KeyKind> kinds) const;
  double checked(const KeyDeclaration& k, double x) const;

  std::shared_ptr<const Params> owned_;  // set for nested tables
  const Params* params_;
  const TableDeclaration* declaration_;
  const LinearModel* model_;
};

}  // namespace rub
