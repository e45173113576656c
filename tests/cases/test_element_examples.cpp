// The examples of every element declaration (and of [damping]) load through the
// case loader, and together they use every declared key, nested keys too: a
// declared key that the builder no longer reads is reported as unknown here,
// so the docs cannot describe a dead key. The probes an example element
// reports are the ones its declaration documents.
#include <doctest/doctest.h>

#include <toml++/toml.h>

#include <filesystem>
#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include <unistd.h>

#include "rub/cases/case.hpp"
#include "rub/elements/damping.hpp"
#include "rub/elements/factory.hpp"
#include "scratch.hpp"

using namespace rub;
namespace fs = std::filesystem;

namespace {

// The model the examples name: disk (x, y, rx, ry), casing (x, y), c1 .. c4 (x, y).
std::string model_table() {
  const std::vector<std::string> dofs = {"disk.x", "disk.y", "disk.rx", "disk.ry", "casing.x",
                                         "casing.y", "c1.x",   "c1.y",    "c2.x",    "c2.y",
                                         "c3.x",     "c3.y",   "c4.x",    "c4.y"};
  std::string m = "[", k = "[", d = "[";
  for (size_t i = 0; i < dofs.size(); ++i) {
    std::string row_m = "[", row_k = "[";
    for (size_t j = 0; j < dofs.size(); ++j) {
      row_m += std::string(j ? ", " : "") + (i == j ? "1.0" : "0.0");
      row_k += std::string(j ? ", " : "") + (i == j ? "1.0e6" : "0.0");
    }
    m += (i ? ", " : "") + row_m + "]";
    k += (i ? ", " : "") + row_k + "]";
    d += std::string(i ? ", " : "") + "\"" + dofs[i] + "\"";
  }
  return "[model]\nmass = " + m + "]\nstiffness = " + k + "]\ndofs = " + d + "]\n";
}

const std::string kCaseHead = "title = \"declaration example\"\n" + model_table() +
                              "[speed]\nomega = 100.0\n";

struct Folder {
  fs::path dir = rub::test::process_dir("rub_test_examples_");
  Folder() {
    fs::create_directories(dir);
    std::ofstream(dir / "force.csv") << "t,force\n0.0,0.0\n1.0,10.0\n";
    // The tables of the tip_contact liner examples.
    std::ofstream(dir / "blade_loading.csv") << "e_m,P_N\n0.0,0.0\n1.0e-4,1.0e3\n3.0e-4,1.5e3\n";
    std::ofstream(dir / "blade_unloading.csv") << "s_m,P_N\n0.0,0.0\n1.0e-4,1.6e3\n";
    std::ofstream(dir / "liner_cut.csv") << "P_N,delta_m\n50.0,0.0\n450.0,4.0e-5\n";
    std::ofstream(dir / "wipeout.csv") << "depth_m,10.0,100.0\n0.0,0.0,0.0\n1.0e-4,1.0,20.0\n";
    std::ofstream(dir / "blade_history.csv") << "t,element,point,plastic_set,peak,tip_wear\n"
                                             << "0.5,1,blade1,1.0e-5,5.0e-5,0\n0.5,1,blade2,0,0,0\n"
                                             << "0.5,1,blade3,2.0e-5,8.0e-5,0\n";
    std::ofstream wear(dir / "wear.csv");
    wear << "t,element,track,cell,angle,wear\n";
    wear.precision(17);
    for (int j = 0; j < 72; ++j)
      wear << "0.5,1,track," << j << "," << (j + 0.5) * 2.0 * 3.14159265358979323846 / 72 << ","
           << 1.0e-6 * (j % 6) << "\n";
  }
  ~Folder() { fs::remove_all(dir); }
};

// The keys used per declaration: a nested table's keys count for its items'
// declaration, whichever key holds it (profile or profiles).
using Used = std::map<const TableDeclaration*, std::set<std::string>>;

void collect(const toml::table& table, const TableDeclaration& decl, Used* used) {
  for (auto&& [k, v] : table) {
    const std::string key(k.str());
    (*used)[&decl].insert(key);
    const KeyDeclaration* kd = decl.find(key);
    if (!kd || !kd->items) continue;
    if (auto* t = v.as_table()) collect(*t, *kd->items, used);
    if (auto* a = v.as_array())
      for (auto&& e : *a)
        if (auto* t = e.as_table()) collect(*t, *kd->items, used);
  }
}

// "name.key" for every key of `decl` and of its nested declarations that no example uses.
std::string missing_keys(const TableDeclaration& decl, const Used& used) {
  std::string out;
  std::vector<const TableDeclaration*> todo{&decl};
  for (size_t i = 0; i < todo.size(); ++i) {
    const auto it = used.find(todo[i]);
    for (const auto& k : todo[i]->keys) {
      if (it == used.end() || !it->second.count(k.name)) out += todo[i]->name + "." + k.name + " ";
      if (k.items && std::find(todo.begin(), todo.end(), k.items) == todo.end())
        todo.push_back(k.items);
    }
  }
  return out;
}

// The parts of a probe name that its docs must mention: "blade3.force" -> "force".
std::string probe_leaf(const std::string& name) {
  const size_t dot = name.rfind('.');
  return dot == std::string::npos ? name : name.substr(dot + 1);
}

}  // namespace

TEST_CASE("every element declaration's examples load and use every declared key") {
  const Folder folder;
  for (const auto* d : element_declarations()) {
    CAPTURE(d->type());
    REQUIRE_FALSE(d->table.examples.empty());
    Used used;
    for (const auto& example : d->table.examples) {
      CAPTURE(example);
      const std::string text = kCaseHead + "[[element]]\ntype = \"" + d->type() + "\"\n" + example + "\n";
      Case c;
      try {
        c = load_case_text(text, folder.dir / "example.toml");
      } catch (const InputError& e) {
        FAIL("the example does not load: " << std::string(e.what()));
      }
      REQUIRE(c.elements.size() == 1);
      collect(*toml::parse(example).as_table(), d->table, &used);
      for (const auto& probe : c.elements[0]->probe_names()) {
        CAPTURE(probe);
        CHECK(d->table.probes.find(probe_leaf(probe)) != std::string::npos);
      }
      if (d->table.probes.empty()) CHECK(c.elements[0]->probe_names().empty());
    }
    const std::string missing = missing_keys(d->table, used);
    INFO("declared keys no example uses: " << missing);
    CHECK(missing.empty());
  }
}

TEST_CASE("the [damping] examples load and use every declared key") {
  const Folder folder;
  const TableDeclaration& d = damping_declaration();
  Used used;
  for (const auto& example : d.examples) {
    CAPTURE(example);
    Case c;
    try {
      c = load_case_text(kCaseHead + "[damping]\n" + example + "\n", folder.dir / "example.toml");
    } catch (const InputError& e) {
      FAIL("the example does not load: " << std::string(e.what()));
    }
    CHECK(c.damping.size() == 1);
    collect(*toml::parse(example).as_table(), d, &used);
  }
  const std::string missing = missing_keys(d, used);
  INFO("declared keys no example uses: " << missing);
  CHECK(missing.empty());
}
