// contacts.csv of the transient job: contacts per revolution of the elements
// with several contact points (the paper's Fig 13), counted at every accepted
// step, and carried over a restart.
#include <doctest/doctest.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rub/cases/case.hpp"
#include "rub/cases/transient_job.hpp"
#include "rub/model/error.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  return rub::test::scratch_dir("rub_test_contacts_", name);
}

rub::Case load(const std::string& text, const fs::path& dir) {
  rub::LoadOptions o;
  o.purpose = rub::CasePurpose::transient;
  o.output_dir = dir / "out";
  std::ofstream(dir / "case.toml") << text;
  return rub::load_case(dir / "case.toml", o);
}

using rub::test::slurp;

std::vector<std::vector<double>> rows_of(const fs::path& p, std::string* header) {
  std::ifstream in(p);
  std::getline(in, *header);
  std::vector<std::vector<double>> rows;
  std::string line, cell;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::vector<double> r;
    while (std::getline(s, cell, ',')) r.push_back(std::stod(cell));
    rows.push_back(r);
  }
  return rows;
}

// A stiff rotor at 10 Hz whose four virtual blades each knock a narrow high spot
// once per revolution (the casing elsewhere is out of reach).
const std::string kKnocks = R"(title = "four blades over a high spot"
[model]
mass = [[10.0, 0.0], [0.0, 10.0]]
stiffness = [[1.0e7, 0.0], [0.0, 1.0e7]]
dofs = ["disk.x", "disk.y"]
[damping]
rayleigh = { alpha = 20.0, beta = 0.0 }
[speed]
hz = 10.0
[[element]]
type = "annular_snub"
rotor = "disk"
blades = 4
stiffness = 1.0e6
clearance = 1.0e-4
profile = { kind = "high_spot", angle = 0.5, width = 0.2, height = 2.0e-4 }
[timedomain]
duration = 0.35
dt_max = 1.0e-4
tolerance = 1.0e-6
displacement_scale = 1.0e-6
[output]
interval = 1.0e-3
checkpoint_interval = 0.1
)";

}  // namespace

TEST_CASE("contacts.csv: one row per revolution, each blade once per pass over the spot") {
  const fs::path d = scratch("knocks");
  const rub::Case c = load(kKnocks, d);
  REQUIRE(rub::run_transient_job(c, {}).exit_code == 0);
  std::string header;
  const auto rows = rows_of(d / "out/contacts.csv", &header);
  CHECK(header == "element,revolution,t_start,t_end,contacts,points");
  REQUIRE(rows.size() == 4);  // three whole revolutions and the half one at the end
  for (size_t r = 0; r < rows.size(); ++r) {
    CAPTURE(r);
    CHECK(rows[r][0] == 1.0);
    CHECK(rows[r][1] == double(r));
    CHECK(rows[r][2] == doctest::Approx(0.1 * r).epsilon(1e-9));
    CHECK(rows[r][3] == doctest::Approx(std::min(0.35, 0.1 * (r + 1))).epsilon(1e-9));
  }
  // Blade j (at theta + j pi/2) meets the spot at 0.5 rad when theta = 0.5 - j pi/2 (mod
  // 2 pi): four knocks in each whole revolution, two in the half one (theta 0.5, 0.5 + pi/2).
  for (size_t r = 0; r < 3; ++r) {
    CHECK(rows[r][4] == 4.0);
    CHECK(rows[r][5] == 4.0);
  }
  CHECK(rows[3][4] == 2.0);
}

TEST_CASE("contacts.csv: an interrupted run restarts to the same file") {
  const fs::path a = scratch("whole");
  REQUIRE(rub::run_transient_job(load(kKnocks, a), {}).exit_code == 0);
  const fs::path b = scratch("interrupted");
  const rub::Case cb = load(kKnocks, b);
  std::atomic<bool> stop{false};
  rub::TransientJobOptions o;
  o.stop = &stop;
  o.on_step = [&](double t) {
    if (t > 0.23) stop = true;  // between checkpoints, in revolution 2
  };
  REQUIRE(rub::run_transient_job(cb, o).exit_code == 130);
  rub::TransientJobOptions again;
  again.restart = true;
  REQUIRE(rub::run_transient_job(cb, again).exit_code == 0);
  CHECK(slurp(b / "out/contacts.csv") == slurp(a / "out/contacts.csv"));
}

TEST_CASE("contacts.csv: a run killed between contacts.state and checkpoint.bin restarts") {
  // contacts.state is replaced before checkpoint.bin; a kill between the two leaves
  // the older checkpoint.bin beside the newer contacts.state, which still holds the
  // older record.
  const fs::path a = scratch("whole2");
  REQUIRE(rub::run_transient_job(load(kKnocks, a), {}).exit_code == 0);
  const fs::path b = scratch("killed");
  const rub::Case cb = load(kKnocks, b);
  const auto stop_after = [](double when, std::atomic<bool>* stop) {
    rub::TransientJobOptions o;
    o.stop = stop;
    o.on_step = [stop, when](double t) {
      if (t > when) *stop = true;
    };
    return o;
  };
  std::atomic<bool> stop1{false}, stop2{false};
  REQUIRE(rub::run_transient_job(cb, stop_after(0.13, &stop1)).exit_code == 130);
  fs::copy_file(b / "out/checkpoint.bin", b / "older.bin");
  rub::TransientJobOptions o2 = stop_after(0.17, &stop2);
  o2.restart = true;
  REQUIRE(rub::run_transient_job(cb, o2).exit_code == 130);
  fs::copy_file(b / "older.bin", b / "out/checkpoint.bin", fs::copy_options::overwrite_existing);
  rub::TransientJobOptions again;
  again.restart = true;
  REQUIRE(rub::run_transient_job(cb, again).exit_code == 0);
  CHECK(slurp(b / "out/contacts.csv") == slurp(a / "out/contacts.csv"));
  // A state file of another run's time is refused.
  fs::remove(b / "out/checkpoint.bin");
  fs::copy_file(a / "out/checkpoint.bin", b / "out/checkpoint.bin");
  std::ofstream(b / "out/contacts.state", std::ios::binary | std::ios::trunc) << "short";
  CHECK_THROWS_WITH_AS(rub::run_transient_job(cb, again), doctest::Contains("contacts.state"),
                       rub::InputError);
}
