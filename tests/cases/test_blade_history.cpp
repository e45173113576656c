// The blade law's committed history across runs (issue 10 item 6; PHYSICS.md
// section 1, 11(g)): rubtm writes blade_history.csv (the plastic set, peak and tip
// wear of every contact point at the end of the run), and a case's
// blade_law.history_file starts the Fig 3 law there instead of virgin, in rubhb
// (its plasticity marched over the samples from that state) as in rubtm.
//
// A Jeffcott rotor (10 kg, 1e6 N/m) with one rigid blade rubs a uniform casing
// 0.1 mm away at 280 rad/s (unbalance orbit 0.18 mm): a synchronous full rub, so
// the blade's compression is constant in its own frame. Its Fig 3 law loads
// along L (1e7 N/m to 1 kN at 0.1 mm, then softer) and unloads along the linear
// U = 1.6e7 s. Checked:
//   - rubtm with a large unbalance yields the blade; blade_history.csv holds the
//     final plastic set (equal to the history's plastic_set probe) and peak;
//   - rubhb from that state (history_file) gives the re-datumed response: the
//     blade p shorter on its unload line, i.e. the same h1 as rubhb with the
//     linear law 1.6e7 N/m at clearance c + p (to 1e-6: the orbit stays on the
//     unload line, below the peak); the virgin blade does not (it rubs at c on
//     L: h1 differs by > 10 %);
//   - a file that does not match the stage, or a linear law given one, is an
//     InputError naming the file, line and key, and rubhb exits 2.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "input_error_of.hpp"
#include "rub/cases/case.hpp"
#include "rub/cases/cli.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;

namespace {

constexpr double kClearance = 1e-4, kUnload = 1.6e7;

fs::path scratch(const std::string& name) { return rub::test::scratch_dir("rub_test_blade_history_", name); }

// The case; `blade_law` is the inline table's body.
std::string case_text(double me, const std::string& blade_law, double clearance = kClearance,
                      int blades = 1) {
  std::ostringstream s;
  s.precision(17);
  s << "title = \"Jeffcott rotor, one blade with the Fig 3 law\"\n"
    << "[model]\nmass = [[10.0, 0.0], [0.0, 10.0]]\nstiffness = [[1.0e6, 0.0], [0.0, 1.0e6]]\n"
    << "dofs = [\"disk.x\", \"disk.y\"]\n"
    << "[damping]\nrayleigh = { alpha = 0.0, beta = 3.0e-4 }\n"
    << "[speed]\nschedule = \"constant\"\nomega = 280.0\n"
    << "[[element]]\ntype = \"unbalance\"\nnode = \"disk\"\nme = " << me << "\n"
    << "[[element]]\ntype = \"tip_contact\"\nblades = " << blades << "\nrotor = \"disk\"\n"
    << "points = [{ name = \"MC\", radius = 0.3 }]\nclearance = " << clearance << "\n"
    << "blade_law = { " << blade_law << " }\n"
    << "[timedomain]\nduration = 0.3\ntolerance = 1.0e-6\ndisplacement_scale = 1.0e-6\n"
    << "dt_max = 5.0e-5\n"
    << "[harmonic]\nharmonics = 6\n"
    << "[output]\ninterval = 1.0e-3\nchannels = [\"disk.x\", \"element.2:blade1.MC.plastic_set\"]\n";
  return s.str();
}

const std::string kPlastic =
    "kind = \"plastic\", loading = [0.0, 0.0, 1.0e-4, 1.0e3, 3.0e-4, 1.5e3], "
    "unloading = [0.0, 0.0, 1.0e-4, 1.6e3]";

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

int run(rub::App app, const fs::path& case_file, const fs::path& out) {
  const std::string c = case_file.string(), o = out.string();
  const char* argv[] = {"rub", c.c_str(), "-o", o.c_str(), "--quiet"};
  return rub::run_cli(app, 5, argv);
}

// Columns of a CSV file with a header row (the last row's values).
std::map<std::string, double> last_row(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line, last;
  std::getline(in, line);
  std::vector<std::string> head;
  std::stringstream h(line);
  for (std::string x; std::getline(h, x, ',');) head.push_back(x);
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  std::map<std::string, double> out;
  std::stringstream r(last);
  std::size_t k = 0;
  for (std::string x; std::getline(r, x, ',') && k < head.size(); ++k) out[head[k]] = std::strtod(x.c_str(), nullptr);
  return out;
}

// The value of field `field` in blade_history.csv's row of `point`.
std::vector<std::string> history_row(const fs::path& csv, const std::string& point) {
  std::ifstream in(csv);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream r(line);
    for (std::string x; std::getline(r, x, ',');) f.push_back(x);
    if (f.size() == 6 && f[2] == point) return f;
  }
  return {};
}

}  // namespace

TEST_CASE("rubtm writes the blade history; rubhb started from it gives the re-datumed response") {
  const fs::path dir = scratch("roundtrip");
  // 1. rubtm with a larger unbalance (free orbit 1.1 mm): the blade yields.
  const fs::path yield_case = write(dir, "yield.toml", case_text(3e-3, kPlastic));
  REQUIRE(run(rub::App::rubtm, yield_case, dir / "tm") == 0);
  const fs::path file = dir / "tm" / "blade_history.csv";
  REQUIRE(fs::exists(file));
  {
    std::ifstream in(file);
    std::string head;
    std::getline(in, head);
    CHECK(head == "t,element,point,plastic_set,peak,tip_wear");
  }
  const std::vector<std::string> row = history_row(file, "blade1.MC");
  REQUIRE(row.size() == 6);
  CHECK(row[1] == "2");
  const double p = std::stod(row[3]), peak = std::stod(row[4]);
  MESSAGE("rubtm yielded the blade: plastic set ", p, " m, peak ", peak, " m");
  CHECK(p > 1e-5);
  CHECK(peak > p);
  // The Fig 3 law: p = e_peak - U^-1(L(e_peak)), and the final probe is the same state.
  const auto h = last_row(dir / "tm" / "history.csv");
  CHECK(h.at("element.2:blade1.MC.plastic_set") == doctest::Approx(p).epsilon(1e-12));

  // 2. rubhb at the base unbalance from that state, from virgin, and the linear
  //    law k_U at clearance c + p that the re-datumed blade must equal.
  const std::string from = kPlastic + ", history_file = \"" + file.string() + "\"";
  const fs::path yielded = write(dir, "yielded.toml", case_text(5e-4, from));
  const fs::path virgin = write(dir, "virgin.toml", case_text(5e-4, kPlastic));
  std::ostringstream linear;
  linear.precision(17);
  linear << "kind = \"linear\", stiffness = " << kUnload;
  const fs::path shifted = write(dir, "shifted.toml", case_text(5e-4, linear.str(), kClearance + p));
  REQUIRE(run(rub::App::rubhb, yielded, dir / "hb_yielded") == 0);
  REQUIRE(run(rub::App::rubhb, virgin, dir / "hb_virgin") == 0);
  REQUIRE(run(rub::App::rubhb, shifted, dir / "hb_shifted") == 0);
  const auto y = last_row(dir / "hb_yielded" / "frf.csv"), v = last_row(dir / "hb_virgin" / "frf.csv"),
             s = last_row(dir / "hb_shifted" / "frf.csv");
  const double hy = y.at("disk.x:h1"), hv = v.at("disk.x:h1"), hs = s.at("disk.x:h1");
  MESSAGE("rubhb disk.x h1: from the yielded state ", hy, " m, re-datumed linear law ", hs,
          " m (relative gap ", std::abs(hy / hs - 1.0), "), virgin ", hv, " m (",
          std::abs(hv / hy - 1.0), " off)");
  CHECK(hs > kClearance + p);  // the shifted orbit rubs (P = k_U (E - p) > 0)
  CHECK(std::abs(hy / hs - 1.0) < 1e-6);
  CHECK(std::abs(hv / hy - 1.0) > 0.1);
}

TEST_CASE("a blade history that does not match the stage: file, line and key; rubhb exits 2") {
  const fs::path dir = scratch("errors");
  const std::string head = "t,element,point,plastic_set,peak,tip_wear\n";
  struct Bad {
    std::string name, text, expect;
    int blades = 1;
  };
  const std::vector<Bad> bad = {
      {"header.csv", "t,element,point,plastic,peak\n0.3,2,blade1.MC,1e-5,2e-5,0\n", ":1: ", 1},
      {"point.csv", head + "0.3,2,blade2.MC,1e-5,2e-5,0\n", ":2: ", 1},
      {"missing.csv", head + "0.3,2,blade1.MC,1e-5,2e-5,0\n", ":2: ", 2},
      {"twice.csv", head + "0.3,2,blade1.MC,1e-5,2e-5,0\n0.3,2,blade1.MC,1e-5,2e-5,0\n", ":3: ", 1},
      {"state.csv", head + "0.3,2,blade1.MC,3e-5,2e-5,0\n", ":2: ", 1},
      {"element.csv", head + "0.3,1,blade1.MC,1e-5,2e-5,0\n", ":2: ", 1},
  };
  for (const Bad& b : bad) {
    CAPTURE(b.name);
    const fs::path f = write(dir, b.name, b.text);
    const std::string law = kPlastic + ", history_file = \"" + f.string() + "\"";
    const fs::path c = write(dir, "case_" + b.name + ".toml", case_text(5e-4, law, kClearance, b.blades));
    const std::string what = rub::testing::input_error_of([&] { rub::load_case(c); });
    MESSAGE(what);
    CHECK(what.find(f.string() + b.expect) != std::string::npos);
    CHECK(what.find("blade_law.history_file") != std::string::npos);
    CHECK(run(rub::App::rubhb, c, dir / ("out_" + b.name)) == 2);
  }
  // A linear law has no history to start from.
  const fs::path ok = write(dir, "ok.csv", head + "0.3,2,blade1.MC,1e-5,2e-5,0\n");
  const fs::path c = write(dir, "linear.toml",
                           case_text(5e-4, "kind = \"linear\", stiffness = 1.0e7, history_file = \"" +
                                               ok.string() + "\""));
  const std::string what = rub::testing::input_error_of([&] { rub::load_case(c); });
  MESSAGE(what);
  CHECK(what.find("history_file") != std::string::npos);
  CHECK(what.find("plastic") != std::string::npos);
}
