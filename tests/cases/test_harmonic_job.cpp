// The steady-state job of rubhb on the paper-sized rotor (data/models/paper_rotor:
// 100 DOFs, 12 virtual blades of an annular snub over a casing ramp against the
// 24-node flexible ring, 50 non-linear DOFs) held at a constant 50 Hz: the H = 25
// point that 12 blades need converges in a few corrector iterations, its rotor
// response agrees with H = 50 (harmonic truncation), and a corrector that runs
// out of iterations reports both sides of its root test as numbers.

#include <doctest/doctest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rub/cases/case.hpp"
#include "rub/cases/harmonic_job.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;
using namespace rub;

namespace {

fs::path scratch(const std::string& name) {
  return rub::test::scratch_dir("rub_test_hb_job_", name);
}

// The paper case at a constant 50 Hz with H harmonics, into `dir`.
Case paper_point(int h, const fs::path& dir, std::vector<std::string> extra = {}) {
  LoadOptions lo;
  lo.purpose = CasePurpose::harmonic;
  lo.removals = {"speed.from_hz", "speed.to_hz", "speed.duration"};
  lo.overrides = {"speed.schedule=constant", "speed.hz=50",
                  "harmonic.harmonics=" + std::to_string(h), "harmonic.stability=none",
                  "output.dir=" + dir.string()};
  lo.overrides.insert(lo.overrides.end(), extra.begin(), extra.end());
  return load_case(fs::path(RUB_MODELS_DIR) / "paper_rotor" / "case.toml", lo);
}

// Column `name` of the first data row of frf.csv.
double frf_value(const fs::path& dir, const std::string& name) {
  std::ifstream in(dir / "frf.csv");
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::stringstream hs(header), rs(row);
  std::string h, v;
  while (std::getline(hs, h, ',') && std::getline(rs, v, ','))
    if (h == name) return std::stod(v);
  FAIL("no column " << name);
  return 0.0;
}

}  // namespace

TEST_CASE("rubhb: the paper rotor at 50 Hz converges at H = 25 and agrees with H = 50") {
  HarmonicJobOptions quiet;
  quiet.quiet = true;
  const fs::path d25 = scratch("h25"), d50 = scratch("h50");
  const HarmonicJobResult r25 = run_harmonic_job(paper_point(25, d25), quiet);
  REQUIRE_MESSAGE(r25.exit_code == 0, r25.summary.message);
  CHECK(r25.summary.points == 1);
  // Newton from the linear guess: a handful of iterations (Ceres' normal equations
  // used to stop after 60 with "not a root").
  CHECK(r25.summary.corrector_iterations <= 8);
  CHECK(r25.summary.message.empty());  // the linear guess converged directly
  const HarmonicJobResult r50 = run_harmonic_job(paper_point(50, d50), quiet);
  REQUIRE_MESSAGE(r50.exit_code == 0, r50.summary.message);
  // The rotor's synchronous response is converged in H to 0.5 %; the blades' rub
  // shows in the 12th harmonic (12 blades), which H = 25 resolves.
  const double h1_25 = frf_value(d25, "disk.x:h1"), h1_50 = frf_value(d50, "disk.x:h1");
  CHECK(h1_25 == doctest::Approx(h1_50).epsilon(5e-3));
  CHECK(frf_value(d25, "disk.x:h12") == doctest::Approx(frf_value(d50, "disk.x:h12")).epsilon(2e-2));
  CHECK(frf_value(d25, "disk.x:h12") > 1e-3 * h1_25);
}

TEST_CASE("rubhb: a corrector out of iterations names both sides of its root test") {
  HarmonicJobOptions quiet;
  quiet.quiet = true;
  const fs::path dir = scratch("one_iteration");
  const HarmonicJobResult r =
      run_harmonic_job(paper_point(5, dir, {"harmonic.max_iterations=1"}), quiet);
  CHECK(r.exit_code == 1);
  const std::string& m = r.summary.message;
  INFO(m);
  CHECK(m.find("not a root: |r| = ") != std::string::npos);
  CHECK(m.find("0.000000") == std::string::npos);
  CHECK(m.find("e+") != std::string::npos);  // |r| ~ 1 N, scale ~ 50 N in scientific notation
  CHECK(m.find("x scale ") != std::string::npos);
}
