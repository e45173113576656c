// The case loader: every v1 key read, unknown keys / wrong types / out-of-range
// values named with file:line:col, --set overrides, and the resolved case
// round-tripping to the same case.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "rub/cases/case.hpp"
#include "rub/model/error.hpp"
#include "scratch.hpp"

namespace fs = std::filesystem;
using rub::Case;
using rub::InputError;
using rub::load_case;
using rub::load_case_text;
using rub::LoadOptions;

namespace {

const fs::path kExamples = RUB_EXAMPLES_DIR;

fs::path scratch(const std::string& name) {
  const fs::path d = rub::test::process_dir("rub_test_cases_") / name;
  fs::create_directories(d);
  return d;
}

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::trunc) << text;
}

// The error message of loading `text` as case.toml (empty when it loads).
std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  LoadOptions o;
  o.overrides = sets;
  try {
    load_case_text(text, scratch("err") / "case.toml", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const std::string kBase = R"(title = "two dofs"
[model]
mass = [[10.0, 0.0], [0.0, 10.0]]
stiffness = [[1.0e6, 0.0], [0.0, 1.0e6]]
dofs = ["disk.x", "disk.y"]
[speed]
omega = 300.0
[[element]]
type = "unbalance"
node = "disk"
me = 5.0e-4
[[element]]
type = "centreline_snub"
rotor = "disk"
clearance = 1.0e-4
stiffness = 1.0e7
[timedomain]
duration = 0.1
)";

std::string strip_comments(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("#", 0) != 0) out += line + "\n";
  return out;
}

}  // namespace

TEST_CASE("the Jeffcott example: every v1 section is read") {
  LoadOptions o;
  o.purpose = rub::CasePurpose::transient;
  const Case c = load_case(kExamples / "jeffcott_snub.toml", o);
  CHECK(c.title == "Jeffcott rotor with a snubber ring");
  REQUIRE(c.model);
  CHECK(c.model->size() == 2);
  CHECK(c.model->mass().coeff(0, 0) == 10.0);
  CHECK(c.model->stiffness().coeff(1, 1) == 1.0e6);
  CHECK(c.model->stiffness().coeff(0, 1) == 0.0);
  CHECK(c.model->dofs().label(1) == "disk.y");
  CHECK(c.model->dofs()[0].partition == rub::Partition::rotor);
  CHECK(c.damping.size() == 1);  // Rayleigh
  REQUIRE(c.elements.size() == 2);
  CHECK(c.element_types[0] == "unbalance");
  CHECK(c.element_types[1] == "centreline_snub");
  CHECK(c.all_elements().size() == 3);
  // Constant speed: omega = 280 rad/s, theta the exact integral.
  const rub::Instant at = c.schedule->at(0.5);
  CHECK(at.omega == doctest::Approx(280.0).epsilon(1e-15));
  CHECK(at.theta == doctest::Approx(140.0).epsilon(1e-14));
  CHECK(c.q0.size() == 2);
  CHECK(c.q0.norm() == 0.0);
  CHECK(c.v0.norm() == 0.0);
  CHECK(c.duration == 0.5);
  CHECK(c.timedomain.scheme == rub::Scheme::generalized_alpha);
  CHECK(c.timedomain.rho_inf == 0.9);
  CHECK(c.timedomain.tolerance == 1e-3);
  CHECK(c.timedomain.dt_max == 1e-4);
  CHECK(c.timedomain.dt_min == 1e-10);
  CHECK(c.harmonic.harmonics == 7);
  CHECK(c.harmonic.samples == 64);
  CHECK_FALSE(c.harmonic.is_continuation());
  CHECK(c.harmonic.from_omega == 280.0);  // one point at the [speed] omega
  CHECK(c.output.interval == 1e-4);
  CHECK(c.output.dir == (kExamples / "out/jeffcott_snub").lexically_normal());
  REQUIRE(c.output.channels.size() == 4);
  CHECK(c.output.channels[0].kind == rub::Channel::Kind::displacement);
  CHECK(c.output.channels[1].dof == 1);
  CHECK(c.output.channels[2].kind == rub::Channel::Kind::probe);
  CHECK(c.output.channels[2].element == 1);
  CHECK(c.output.fft_channels == std::vector<std::string>{"disk.x"});
  CHECK(c.output.fft_start == 0.25);
  CHECK(c.output.fft_end == 0.5);  // default: the duration
  CHECK(c.output.fft_window == "hann");
}

TEST_CASE("initial state, velocity channels and defaults") {
  const std::string text = kBase + R"(scheme = "newmark"
[initial]
displacement = { "disk.x" = 1.0e-4 }
velocity = { disk = { y = 0.5 } }
[output]
channels = ["disk.x:v", "disk.y"]
interval = 1e-3
)";
  const Case c = load_case_text(text, scratch("init") / "case.toml");
  CHECK(c.q0(0) == 1e-4);
  CHECK(c.q0(1) == 0.0);
  CHECK(c.v0(1) == 0.5);
  CHECK(c.timedomain.scheme == rub::Scheme::newmark);
  CHECK(c.output.channels[0].kind == rub::Channel::Kind::velocity);
  CHECK(c.output.checkpoint_interval == doctest::Approx(0.01));  // duration / 10
  // Defaults are written into the resolved case.
  CHECK(c.resolved.find("dt_min = 1e-10") != std::string::npos);
  CHECK(c.resolved.find("rho_inf = 0.9") != std::string::npos);
  CHECK(c.resolved.find("fft_window = \"hann\"") != std::string::npos);
  CHECK(c.resolved.find("schedule = \"constant\"") != std::string::npos);
  CHECK(c.resolved.find("title = \"two dofs\"") != std::string::npos);
}

TEST_CASE("an unknown key is named with file:line:col and the allowed keys") {
  std::string text = kBase;
  text.replace(text.find("clearance = 1.0e-4"), 9, "clearence");
  const std::string m = error_of(text);
  // [[element]] 2 opens on line 12; the misspelt key is on line 15 (a required
  // key missing is reported first, at the table).
  CHECK(m.find("case.toml:") != std::string::npos);
  CHECK(m.find("[element 2]") != std::string::npos);
  CHECK(m.find("clearance") != std::string::npos);

  // A key the element does not use at all: reported after building it.
  const std::string m2 = error_of(kBase + "[output]\nintervall = 1e-3\n");
  CHECK(m2.find("case.toml:20:1: [output] unknown key 'intervall'") != std::string::npos);
  CHECK(m2.find("allowed here:") != std::string::npos);
  CHECK(m2.find("interval") != std::string::npos);

  std::string text3 = kBase;
  text3.insert(text3.find("[[element]]\ntype = \"centreline"), "colour = \"red\"\n");
  const std::string m3 = error_of(text3);
  CHECK(m3.find("case.toml:12:1: [element 1] unknown key 'colour'") != std::string::npos);
  CHECK(m3.find("me") != std::string::npos);

  const std::string m4 = error_of("speeed = 3\n" + kBase);
  CHECK(m4.find("case.toml:1:1: unknown top-level key 'speeed'") != std::string::npos);
  CHECK(m4.find("timedomain") != std::string::npos);
}

TEST_CASE("wrong types and out-of-range values name the key and the constraint") {
  CHECK(error_of(kBase + "dt_max = \"fast\"\n").find(
            "case.toml:19:1: [timedomain] dt_max = \"fast\": expected a number, got a string") !=
        std::string::npos);
  CHECK(error_of(kBase + "rho_inf = 1.5\n").find("[timedomain] rho_inf = 1.5: must be in [0, 1]") !=
        std::string::npos);
  CHECK(error_of(kBase + "scheme = \"euler\"\n").find("expected one of generalized-alpha") !=
        std::string::npos);
  CHECK(error_of(kBase + "dt_min = 1.0\n").find("dt_min = 1.0: must be <= dt_max") !=
        std::string::npos);
  CHECK(error_of(kBase + "adaptive = 1\n").find("expected true or false") != std::string::npos);
  // Constraints checked by MarcherOptions::validate() are located at their key too.
  CHECK(error_of(kBase + "scheme = \"hht\"\nrho_inf = 0.3\n")
            .find("case.toml:20:1: [timedomain] rho_inf = 0.3: must be in [0.5, 1] for the hht") !=
        std::string::npos);
  CHECK(error_of(kBase + "newton_tolerance = 2.0\n").find("case.toml:19:1: [timedomain] newton_tolerance") !=
        std::string::npos);
  CHECK(error_of(kBase + "quiet_steps = 0\n").find("quiet_steps = 0: must be >= 1") != std::string::npos);
  std::string neg = kBase;
  neg.replace(neg.find("clearance = 1.0e-4"), 18, "clearance = -1.0e-4");
  const std::string m = error_of(neg);
  CHECK(m.find("case.toml:15:") != std::string::npos);
  CHECK(m.find("clearance") != std::string::npos);
  CHECK(m.find(">= 0") != std::string::npos);
  CHECK(error_of(kBase + "[harmonic]\nharmonics = 0\n").find("harmonics = 0: must be >= 1") !=
        std::string::npos);
  CHECK(error_of(kBase + "[harmonic]\nharmonics = 4\nsamples = 8\n")
            .find("case.toml:21:1: [harmonic] samples = 8: must be 0 (automatic) or > 2 * harmonics") !=
        std::string::npos);
  CHECK(error_of(kBase + "[harmonic]\nfrom_hz = 10.0\n").find("from_hz = 10.0: needs to_hz") !=
        std::string::npos);
  CHECK(error_of(kBase + "[output]\nfft_channels = [\"disk.x\"]\nfft_start = 1.0\n")
            .find("[output] fft_start = 1.0: must be < the duration (0.1 s)") != std::string::npos);
  CHECK(error_of(kBase + "[output]\nchannels = [\"disk.z\"]\n").find("no DOF 'disk.z'") !=
        std::string::npos);
  CHECK(error_of(kBase + "[initial]\ndisplacement = { \"hub.x\" = 1.0 }\n")
            .find("'hub.x' is not a DOF of the model") != std::string::npos);
  // A transient run needs a duration.
  std::string no_duration = kBase.substr(0, kBase.find("[timedomain]"));
  LoadOptions o;
  o.purpose = rub::CasePurpose::transient;
  CHECK_THROWS_WITH_AS(load_case_text(no_duration, scratch("d") / "case.toml", o),
                       doctest::Contains("[timedomain] duration: missing"), InputError);
  CHECK_NOTHROW(load_case_text(no_duration, scratch("d") / "case.toml"));
}

TEST_CASE("harmonic speed ranges are converted to rad/s") {
  const Case c = load_case_text(kBase + "[harmonic]\nfrom_hz = 10.0\nto_hz = 20.0\nstep = 0.5\n",
                                scratch("h") / "case.toml");
  CHECK(c.harmonic.is_continuation());
  CHECK(c.harmonic.from_omega == doctest::Approx(2 * M_PI * 10.0).epsilon(1e-15));
  CHECK(c.harmonic.to_omega == doctest::Approx(2 * M_PI * 20.0).epsilon(1e-15));
  CHECK(c.harmonic.step == doctest::Approx(2 * M_PI * 0.5).epsilon(1e-15));  // in Hz like the range
  CHECK(c.harmonic.samples == 0);              // automatic ...
  CHECK(c.harmonic.resolved_samples() == 32);  // ... the smallest power of two > 4 H = 28
  const Case r = load_case_text(kBase + "[harmonic]\nfrom_rpm = 600.0\nto_rpm = 1200.0\nharmonics = 3\n",
                                scratch("h") / "case.toml");
  CHECK(r.harmonic.from_omega == doctest::Approx(20 * M_PI).epsilon(1e-15));
  CHECK(r.harmonic.harmonics == 3);
  CHECK(error_of(kBase + "[harmonic]\nfrom_hz = 1.0\nto_hz = 2.0\nfrom_omega = 1.0\nto_omega = 3.0\n")
            .find("give one speed range only") != std::string::npos);
  CHECK(error_of(kBase + "[harmonic]\nstability = \"lyapunov\"\n").find("case.toml:20:1: [harmonic] stability") !=
        std::string::npos);
}

TEST_CASE("--set overrides any key before checking") {
  LoadOptions o;
  o.overrides = {"timedomain.dt_max=1e-5", "element.2.clearance=2e-4", "speed.omega=250",
                 "initial.displacement.\"disk.y\"=3e-5", "timedomain.scheme=hht",
                 "output.channels=[\"disk.y\"]"};
  const Case c = load_case_text(kBase, scratch("set") / "case.toml", o);
  CHECK(c.timedomain.dt_max == 1e-5);
  CHECK(c.timedomain.scheme == rub::Scheme::hht);
  CHECK(c.schedule->at(1.0).omega == 250.0);
  CHECK(c.q0(1) == 3e-5);
  CHECK(c.output.channels.size() == 1);
  CHECK(c.resolved.find("clearance = 2e-04") != std::string::npos);
  // The bracket form is the same path.
  o.overrides = {"element[2].clearance=3e-4"};
  CHECK(load_case_text(kBase, scratch("set") / "case.toml", o).resolved.find("clearance = 3e-04") !=
        std::string::npos);
  // Errors from overridden values name the --set.
  CHECK(error_of(kBase, {"timedomain.dt_max=-1"}).find(
            "case.toml: --set timedomain.dt_max=-1: [timedomain] dt_max = -1: must be > 0") !=
        std::string::npos);
  CHECK(error_of(kBase, {"timedomain.dtmax=1"}).find("unknown key 'dtmax'") != std::string::npos);
  CHECK(error_of(kBase, {"timedomain.dt_max"}).find("--set timedomain.dt_max: expected key=value") !=
        std::string::npos);
  CHECK(error_of(kBase, {"element.7.clearance=1"}).find("index 7 but 'element' has 2 entries") !=
        std::string::npos);
  CHECK(error_of(kBase, {"title.x=1"}).find("'title' is a value, not a table") != std::string::npos);
  // An index past what std::stol holds is bad input, not an uncaught std::out_of_range (fuzz_case_toml).
  CHECK(error_of(kBase, {"element.66666666666666666666.clearance=1"})
            .find("--set element.66666666666666666666.clearance=1: array index 66666666666666666666 is "
                  "out of range") != std::string::npos);
  CHECK(error_of(kBase, {"element[1234567890].clearance=1"}).find("is out of range") !=
        std::string::npos);
}

TEST_CASE("error_time: the run's duration by default, seconds or 0 when given") {
  LoadOptions o;
  // kBase has duration 0.1 and no error_time: the tolerance bounds the whole run.
  Case c = load_case_text(kBase, scratch("et") / "case.toml", o);
  CHECK(c.duration == 0.1);
  CHECK(c.timedomain.error_time == c.duration);
  CHECK(c.resolved.find("error_time = \"duration\"") != std::string::npos);
  o.overrides = {"timedomain.duration=2.5"};
  CHECK(load_case_text(kBase, scratch("et") / "case.toml", o).timedomain.error_time == 2.5);
  o.overrides = {"timedomain.error_time=\"duration\"", "timedomain.duration=3"};
  CHECK(load_case_text(kBase, scratch("et") / "case.toml", o).timedomain.error_time == 3.0);
  o.overrides = {"timedomain.error_time=0.25"};
  c = load_case_text(kBase, scratch("et") / "case.toml", o);
  CHECK(c.timedomain.error_time == 0.25);
  CHECK(c.resolved.find("error_time = 0.25") != std::string::npos);
  o.overrides = {"timedomain.error_time=0"};
  CHECK(load_case_text(kBase, scratch("et") / "case.toml", o).timedomain.error_time == 0.0);
  CHECK(error_of(kBase, {"timedomain.error_time=\"run\""})
            .find("--set timedomain.error_time=\"run\": [timedomain] error_time = \"run\": expected a "
                  "time in seconds (0: error per step) or \"duration\"") != std::string::npos);
  CHECK(error_of(kBase, {"timedomain.error_time=-1"}).find("error_time") != std::string::npos);
  CHECK(error_of(kBase, {"timedomain.error_time=true"}).find("error_time") != std::string::npos);
}

TEST_CASE("--unset removes a key or an element before the --set options") {
  const std::string ramp = kBase.substr(0, kBase.find("[speed]")) +
                           "[speed]\nschedule = \"ramp\"\nfrom_omega = 100.0\nto_omega = 300.0\n"
                           "duration = 0.1\n" + kBase.substr(kBase.find("[[element]]"));
  auto load = [&](std::vector<std::string> removals, std::vector<std::string> sets) {
    LoadOptions o;
    o.removals = std::move(removals);
    o.overrides = std::move(sets);
    return load_case_text(ramp, scratch("unset") / "case.toml", o);
  };
  // A ramp case switched to one speed: without the --unset its ramp keys are unknown.
  CHECK_THROWS_WITH_AS(load({}, {"speed.schedule=constant", "speed.omega=250"}),
                       doctest::Contains("[speed] unknown key"), InputError);
  const Case c = load({"speed.from_omega", "speed.to_omega", "speed.duration"},
                      {"speed.schedule=constant", "speed.omega=250"});
  CHECK(c.schedule->at(0.05).omega == 250.0);
  CHECK(c.resolved.find("from_omega") == std::string::npos);
  // A whole element: the snub goes, the unbalance stays.
  const Case free = load({"element.2"}, {});
  REQUIRE(free.elements.size() == 1);
  CHECK(free.element_types[0] == "unbalance");
  // Errors name the --unset.
  CHECK_THROWS_WITH_AS(load({"speed.omegaa"}, {}),
                       doctest::Contains("--unset speed.omegaa: no key 'speed.omegaa'"), InputError);
  CHECK_THROWS_WITH_AS(load({"element.3"}, {}),
                       doctest::Contains("index 3 but 'element' has 2 entries"), InputError);
  CHECK_THROWS_WITH_AS(load({"speed.duration=1"}, {}),
                       doctest::Contains("expected a key without a value"), InputError);
}

TEST_CASE("the resolved case round-trips") {
  for (const char* name : {"jeffcott_snub.toml", "duffing.toml", "gap_oscillator.toml"}) {
    CAPTURE(name);
    const Case a = load_case(kExamples / name);
    const fs::path copy = scratch("round") / name;
    write(copy, a.resolved);
    const Case b = load_case(copy);
    CHECK(strip_comments(a.resolved) == strip_comments(b.resolved));
    CHECK(a.title == b.title);
    CHECK((a.model->mass() - b.model->mass()).norm() == 0.0);
    CHECK((a.model->stiffness() - b.model->stiffness()).norm() == 0.0);
    CHECK(a.elements.size() == b.elements.size());
    CHECK(a.damping.size() == b.damping.size());
    CHECK(a.timedomain.dt_max == b.timedomain.dt_max);
    CHECK(a.timedomain.rho_inf == b.timedomain.rho_inf);
    CHECK(a.duration == b.duration);
    CHECK(a.output.dir == b.output.dir);
    CHECK(a.output.channels.size() == b.output.channels.size());
    CHECK(a.harmonic.samples == b.harmonic.samples);
    CHECK(a.schedule->at(0.37).theta == b.schedule->at(0.37).theta);
  }
}

TEST_CASE("model files are read relative to the case file; the resolved case holds absolute paths") {
  const fs::path d = scratch("files");
  fs::create_directories(d / "model");
  write(d / "model/M.mtx", "%%MatrixMarket matrix coordinate real symmetric\n2 2 2\n1 1 2.0\n2 2 3.0\n");
  write(d / "model/K.mtx",
        "%%MatrixMarket matrix coordinate real symmetric\n2 2 3\n1 1 200.0\n2 1 -50.0\n2 2 300.0\n");
  write(d / "model/dofs.csv", "index,node,component,partition\n1,hub,x,rotor\n2,hub,y,rotor\n");
  const std::string text = R"([model]
mass = "model/M.mtx"
stiffness = "model/K.mtx"
dofs = "model/dofs.csv"
[speed]
omega = 10.0
)";
  write(d / "case.toml", text);
  const Case c = load_case(d / "case.toml");
  CHECK(c.model->mass().coeff(1, 1) == 3.0);
  CHECK(c.model->stiffness().coeff(0, 1) == -50.0);  // the other triangle filled in
  CHECK(c.model->stiffness().coeff(1, 0) == -50.0);
  CHECK(c.model->dofs().label(0) == "hub.x");
  CHECK(c.resolved.find(fs::absolute(d / "model/M.mtx").lexically_normal().string()) !=
        std::string::npos);
  // The resolved case loads from elsewhere.
  const fs::path other = scratch("files_elsewhere") / "case.toml";
  write(other, c.resolved);
  const Case b = load_case(other);
  CHECK((b.model->stiffness() - c.model->stiffness()).norm() == 0.0);
  // A bad matrix file names the case line and the matrix file.
  write(d / "model/K.mtx", "%%MatrixMarket matrix coordinate real symmetric\n2 2 3\n1 1 200.0\n");
  try {
    load_case(d / "case.toml");
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    const std::string m = e.what();
    CHECK(m.find("case.toml:1:1: [model]: ") != std::string::npos);
    CHECK(m.find("K.mtx") != std::string::npos);
  }
}

TEST_CASE("TOML syntax errors name the line and column") {
  const std::string m = error_of("title = \"x\"\n[model\nmass = 1\n");
  CHECK(m.find("case.toml:2:") != std::string::npos);
  CHECK(m.find("TOML syntax error") != std::string::npos);
}

TEST_CASE("a DMIG punch file gives the matrices and the DOF map from its cards") {
  const fs::path d = scratch("dmig");
  const std::string pch = (fs::path(RUB_EXAMPLES_DIR) / "../../tests/corpus/data/dmig_good.pch").lexically_normal().string();
  const std::string text = "[model]\nmass = \"" + pch + "\"\nmass_name = \"MAAX\"\nstiffness = \"" + pch +
                           "\"\nstiffness_name = \"KAAX\"\n[speed]\nomega = 1.0\n";
  const Case c = load_case_text(text, d / "case.toml");
  REQUIRE(c.model->size() == 4);
  CHECK(c.model->dofs().label(0) == "q7");
  CHECK(c.model->dofs().label(1) == "101.x");
  CHECK(c.model->dofs().label(3) == "102.rz");
  CHECK(c.model->stiffness().coeff(0, 0) == 4.0e3);    // "04.+3"
  CHECK(c.model->stiffness().coeff(1, 1) == 3.5e5);    // "3.5+5"
  CHECK(c.model->stiffness().coeff(0, 1) == -1.0e3);   // "-1.0D+3", mirrored from the upper triangle
  CHECK(c.model->mass().coeff(2, 1) == 0.125);         // "1.25-1"
  CHECK(c.output.channels.size() == 4);                // every DOF by default
}
