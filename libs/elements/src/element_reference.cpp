// The element reference (element_reference.hpp): Markdown and plain text from
// the declarations.

#include "rub/elements/element_reference.hpp"

#include <set>
#include <sstream>
#include <variant>

#include "element_support.hpp"
#include "rub/elements/damping.hpp"
#include "rub/elements/factory.hpp"

namespace rub {
namespace {

std::string kind_name(KeyKind kind) {
  switch (kind) {
    case KeyKind::number: return "number";
    case KeyKind::integer: return "integer";
    case KeyKind::boolean: return "boolean";
    case KeyKind::string: return "string";
    case KeyKind::node: return "node id";
    case KeyKind::nodes: return "array of node ids";
    case KeyKind::dof: return "DOF label";
    case KeyKind::dofs: return "array of DOF labels";
    case KeyKind::numbers: return "array of numbers";
    case KeyKind::number_or_numbers: return "number or array of numbers";
    case KeyKind::path: return "file path";
    case KeyKind::table: return "inline table";
    case KeyKind::tables: return "array of tables";
  }
  return "?";
}

std::string default_text(const KeyDefault& d) {
  if (d.kind == KeyDefault::Kind::required) return "required";
  if (!d.text.empty()) return d.text;
  if (d.kind == KeyDefault::Kind::absent) return "none";
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, double>) return detail::format_number(x);
        else if constexpr (std::is_same_v<T, long>) return std::to_string(x);
        else if constexpr (std::is_same_v<T, bool>) return x ? "true" : "false";
        else return "\"" + x + "\"";
      },
      d.value);
}

// The constraint column: the range, the choices, the builder's constraint.
std::string constraint_text(const KeyDeclaration& k) {
  std::string out;
  auto add = [&out](const std::string& s) {
    if (s.empty()) return;
    out += (out.empty() ? "" : "; ") + s;
  };
  if (k.range) add(k.range->describe());
  if (!k.choices.empty()) {
    std::string c;
    for (size_t i = 0; i < k.choices.size(); ++i) c += (i ? " | " : "") + k.choices[i];
    add(c);
  }
  add(k.constraint);
  return out;
}

// A Markdown table cell: '|' escaped.
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string code(const std::string& s) { return "`" + s + "`"; }

std::string capitalised(std::string s) {
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s;
}

// What an example of `table` opens with: "[damping]" or "[[element]]\ntype = ...".
std::string example_opening(const TableDeclaration& table) {
  if (table.name.front() == '[') return table.name + "\n";
  return "[[element]]\ntype = \"" + table.name + "\"\n";
}

// "`profile` / `profiles` entries (casing profile)", or "`rayleigh` entries".
std::string nested_heading(const std::vector<std::string>& keys, const TableDeclaration& items,
                           bool markdown) {
  std::string out;
  for (size_t i = 0; i < keys.size(); ++i)
    out += (i ? " / " : "") + (markdown ? "`" + keys[i] + "`" : keys[i]);
  out += " entries";
  if (!(keys.size() == 1 && keys[0] == items.name)) out += " (" + items.name + ")";
  return out;
}

// The nested tables of `table` (their declarations, first occurrence order) and
// the keys that hold each.
struct Nested {
  const TableDeclaration* items;
  std::vector<std::string> keys;
};
std::vector<Nested> nested_of(const TableDeclaration& table) {
  std::vector<Nested> out;
  for (const auto& k : table.keys) {
    if (!k.items) continue;
    bool found = false;
    for (auto& n : out)
      if (n.items == k.items) {
        n.keys.push_back(k.name);
        found = true;
      }
    if (!found) out.push_back({k.items, {k.name}});
  }
  return out;
}

void markdown_table(std::ostringstream& out, const TableDeclaration& table, const std::string& heading,
                    int depth) {
  out << std::string(static_cast<size_t>(depth), '#') << " " << heading << "\n\n";
  out << capitalised(table.summary);
  if (!table.header.empty()) out << " (`" << table.header << "`)";
  out << ".\n\n";
  out << "| key | type | default | unit | constraint | meaning |\n";
  out << "|---|---|---|---|---|---|\n";
  for (const auto& k : table.keys) {
    std::string meaning = k.meaning;
    if (k.items) meaning += " (entries below)";
    out << "| " << code(k.name) << " | " << kind_name(k.kind) << " | "
        << cell(default_text(k.fallback)) << " | " << cell(k.unit) << " | "
        << cell(constraint_text(k)) << " | " << cell(meaning) << " |\n";
  }
  out << "\n";
  if (!table.rules.empty()) {
    out << "Rules: ";
    for (size_t i = 0; i < table.rules.size(); ++i) out << (i ? "; " : "") << table.rules[i];
    out << ".\n\n";
  }
  if (!table.probes.empty()) out << "Probes: " << table.probes << ".\n\n";
  if (!table.examples.empty()) {
    out << (table.examples.size() == 1 ? "Example:" : "Examples:") << "\n\n```toml\n";
    for (size_t i = 0; i < table.examples.size(); ++i)
      out << (i ? "\n" : "") << example_opening(table) << table.examples[i] << "\n";
    out << "```\n\n";
  }
  for (const auto& n : nested_of(table))
    markdown_table(out, *n.items, nested_heading(n.keys, *n.items, true), depth + 1);
}

void text_table(std::ostringstream& out, const TableDeclaration& table, const std::string& title,
                const std::string& indent) {
  out << indent << title << " -- " << table.summary;
  if (!table.header.empty()) out << " (" << table.header << ")";
  out << "\n";
  size_t width = 0;
  for (const auto& k : table.keys) width = std::max(width, k.name.size());
  for (const auto& k : table.keys) {
    out << indent << "  " << k.name << std::string(width + 2 - k.name.size(), ' ')
        << kind_name(k.kind) << ", " << default_text(k.fallback);
    if (!k.unit.empty()) out << ", " << k.unit;
    const std::string c = constraint_text(k);
    if (!c.empty()) out << "; " << c;
    out << "\n" << indent << "  " << std::string(width + 2, ' ') << k.meaning << "\n";
  }
  for (const auto& r : table.rules) out << indent << "  rule: " << r << "\n";
  if (!table.probes.empty()) out << indent << "  probes: " << table.probes << "\n";
  for (const auto& e : table.examples) {
    out << indent << "  example:\n";
    std::istringstream lines(example_opening(table) + e);
    for (std::string line; std::getline(lines, line);) out << indent << "    " << line << "\n";
  }
  for (const auto& n : nested_of(table))
    text_table(out, *n.items, nested_heading(n.keys, *n.items, false), indent + "  ");
}

}  // namespace

std::string table_markdown(const TableDeclaration& table, int depth) {
  std::ostringstream out;
  markdown_table(out, table, code(table.name), depth);
  return out.str();
}

std::string element_reference_markdown() {
  std::ostringstream out;
  out << "\n" << table_markdown(damping_declaration(), 3);
  out << "### Element types\n\n";
  out << "Every `[[element]]` table has `type` = one of: ";
  const auto types = element_types();
  for (size_t i = 0; i < types.size(); ++i) out << (i ? ", " : "") << code(types[i]);
  out << ". The examples name the nodes of a model with a rotor node `disk` (x, y, rx, ry), "
         "a casing node `casing` (x, y) and ring nodes `c1` .. `c4` (x, y).\n\n";
  for (const auto* d : element_declarations()) out << table_markdown(d->table, 4);
  return out.str();
}

std::string element_reference_text(std::string_view type) {
  std::ostringstream out;
  if (type.empty() || type == "damping" || type == "[damping]")
    text_table(out, damping_declaration(), "[damping]", "");
  for (const auto* d : element_declarations()) {
    if (!type.empty() && d->type() != type) continue;
    if (!out.str().empty()) out << "\n";
    text_table(out, d->table, d->type(), "");
  }
  if (out.str().empty()) {
    std::string known;
    for (const auto& t : element_types()) known += ", " + t;
    throw InputError("--list-elements " + std::string(type) +
                     ": unknown element type (known: damping" + known + ")");
  }
  return out.str();
}

namespace {

void find_block(const std::string& document, size_t* begin, size_t* end) {
  *begin = document.find(kReferenceBegin);
  *end = document.find(kReferenceEnd);
  if (*begin == std::string::npos || *end == std::string::npos || *end < *begin)
    throw InputError("the document has no element reference block (the markers " +
                     std::string(kReferenceBegin) + " and " + std::string(kReferenceEnd) + ")");
  *begin += kReferenceBegin.size();
}

}  // namespace

std::string reference_block_of(const std::string& document) {
  size_t begin, end;
  find_block(document, &begin, &end);
  return document.substr(begin, end - begin);
}

std::string replace_reference_block(const std::string& document, const std::string& block) {
  size_t begin, end;
  find_block(document, &begin, &end);
  return document.substr(0, begin) + block + document.substr(end);
}

}  // namespace rub
