// The element reference in data/examples/README.md is the one the declarations
// generate: a key added without docs, or docs of a removed key, fails here.
// Fix: cmake --build build --target element_docs (rewrites the README block).
#include "rub/elements/element_reference.hpp"

#include <doctest/doctest.h>

#include <fstream>
#include <sstream>
#include <variant>

#include "rub/elements/damping.hpp"
#include "rub/elements/factory.hpp"

using namespace rub;

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "cannot read " << path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kReadme = std::string(RUB_SOURCE_DIR) + "/data/examples/README.md";

// The first line where a and b differ, for the failure message.
std::string first_difference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(sa, la));
    const bool gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return "none";
    if (!ga || !gb || la != lb)
      return "block line " + std::to_string(line) + ":\n  README:       " + (ga ? la : "<end>") +
             "\n  declarations: " + (gb ? lb : "<end>");
  }
}

// Every declaration reachable from the registry: [damping], the element types
// and their nested tables.
std::vector<const TableDeclaration*> all_tables() {
  std::vector<const TableDeclaration*> out{&damping_declaration()};
  for (const auto* d : element_declarations()) out.push_back(&d->table);
  for (size_t i = 0; i < out.size(); ++i)
    for (const auto& k : out[i]->keys)
      if (k.items && std::find(out.begin(), out.end(), k.items) == out.end())
        out.push_back(k.items);
  return out;
}

}  // namespace

TEST_CASE("data/examples/README.md holds the reference the declarations generate") {
  const std::string readme = read_file(kReadme);
  const std::string block = reference_block_of(readme);
  const std::string generated = element_reference_markdown();
  INFO("the README's element reference differs from the declarations at "
       << first_difference(block, generated)
       << "\nrun: cmake --build build --target element_docs");
  CHECK(block == generated);
}

TEST_CASE("the reference names every registered type and every declared key") {
  const std::string md = element_reference_markdown();
  for (const auto* d : element_declarations()) {
    CAPTURE(d->type());
    CHECK(md.find("#### `" + d->type() + "`") != std::string::npos);
    for (const auto& k : d->table.keys) {
      CAPTURE(k.name);
      CHECK(table_markdown(d->table).find("| `" + k.name + "` |") != std::string::npos);
    }
  }
  const std::string text = element_reference_text("annular_snub");
  CHECK(text.find("annular_snub -- ") == 0);
  CHECK(text.find("ring_nodes") != std::string::npos);
  CHECK(text.find("kind") != std::string::npos);  // the nested profile entries
  CHECK(text.find("cubic_spring") == std::string::npos);
  CHECK_THROWS_WITH_AS(element_reference_text("wobbler"),
                       doctest::Contains("unknown element type (known: damping, annular_snub"),
                       InputError);
}

TEST_CASE("every declaration is complete and its defaults have the key's type") {
  for (const auto* t : all_tables()) {
    CAPTURE(t->name);
    CHECK(!t->summary.empty());
    CHECK(!t->keys.empty());
    for (size_t i = 0; i < t->keys.size(); ++i) {
      const KeyDeclaration& k = t->keys[i];
      CAPTURE(k.name);
      CHECK(!k.meaning.empty());
      for (size_t j = 0; j < i; ++j) CHECK(t->keys[j].name != k.name);
      const bool nested = k.kind == KeyKind::table || k.kind == KeyKind::tables;
      CHECK(nested == (k.items != nullptr));
      const bool numeric = k.kind == KeyKind::number || k.kind == KeyKind::integer ||
                           k.kind == KeyKind::numbers || k.kind == KeyKind::number_or_numbers;
      if (k.range) CHECK(numeric);
      if (!k.choices.empty()) CHECK(k.kind == KeyKind::string);
      if (k.fallback.kind != KeyDefault::Kind::value) continue;
      const auto& v = k.fallback.value;
      switch (k.kind) {
        case KeyKind::number: CHECK(std::holds_alternative<double>(v)); break;
        case KeyKind::integer: CHECK(std::holds_alternative<long>(v)); break;
        case KeyKind::boolean: CHECK(std::holds_alternative<bool>(v)); break;
        case KeyKind::string:
        case KeyKind::node: CHECK(std::holds_alternative<std::string>(v)); break;
        default: FAIL_CHECK("a default is only supported for scalar kinds");
      }
      if (k.range && std::holds_alternative<double>(v))
        CHECK(k.range->contains(std::get<double>(v)));
      if (k.range && std::holds_alternative<long>(v))
        CHECK(k.range->contains(static_cast<double>(std::get<long>(v))));
    }
  }
}

TEST_CASE("the block is replaced between its markers and only there") {
  const std::string doc = "intro\n" + std::string(kReferenceBegin) + "\nold\n" +
                          std::string(kReferenceEnd) + "\noutro\n";
  const std::string out = replace_reference_block(doc, "\nnew\n");
  CHECK(out == "intro\n" + std::string(kReferenceBegin) + "\nnew\n" +
                   std::string(kReferenceEnd) + "\noutro\n");
  CHECK(reference_block_of(out) == "\nnew\n");
  CHECK_THROWS_AS(reference_block_of("no markers here"), InputError);
  CHECK_THROWS_AS(replace_reference_block(std::string(kReferenceEnd) + std::string(kReferenceBegin), ""),
                  InputError);
}
