// rubhb on periodic problems only (issue 16 item 4) and the frozen liner of
// harmonic balance (issue 10 item 6): each refusal exits 2 with a message naming
// the file and line, the element and the key; a frozen state is written into
// summary.json "notes" and printed once; a rubtm wear.csv read back as a frozen
// liner, and one that does not match the liner, which is an error naming the
// file, line and key.
#include <doctest/doctest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "rub/cases/case.hpp"
#include "scratch.hpp"

extern char** environ;
namespace fs = std::filesystem;
using rub::test::slurp;

namespace {

struct Run {
  int code = -1;
  std::string out, err;
};

Run run(const char* exe, const std::vector<std::string>& args, const fs::path& dir) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, (dir / "out").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, (dir / "err").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> all = {exe};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  REQUIRE(posix_spawn(&pid, exe, &actions, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  return {WEXITSTATUS(status), slurp(dir / "out"), slurp(dir / "err")};
}

// A Jeffcott rotor (unbalance response 1.8e-4 m at 280 rad/s) and one element.
std::string jeffcott(const std::string& speed, const std::string& element,
                     const std::string& harmonic = "") {
  return "[model]\nmass = [[10.0, 0.0], [0.0, 10.0]]\nstiffness = [[1.0e6, 0.0], [0.0, 1.0e6]]\n"
         "dofs = [\"disk.x\", \"disk.y\"]\n[damping]\nrayleigh = { alpha = 0.0, beta = 3.0e-4 }\n"
         "[speed]\n" + speed + "\n"
         "[[element]]\ntype = \"unbalance\"\nnode = \"disk\"\nme = 5.0e-4\n"
         "[[element]]\n" + element + "\n"
         "[timedomain]\nduration = 0.1\n[harmonic]\nharmonics = 4\n" + harmonic + "\n"
         "[output]\ndir = \"out\"\nchannels = [\"disk.x\", \"disk.y\"]\n";
}

const std::string kConstant = "omega = 280.0";

fs::path write(const fs::path& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir / name) << text;
  return dir / name;
}

// The case's refusal: exit 2, the file and the element's line, every fragment.
void refused(const fs::path& dir, const fs::path& file, int line,
             const std::vector<std::string>& fragments, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {file.string(), "--check"};
  args.insert(args.end(), extra.begin(), extra.end());
  const Run r = run(RUB_RUBHB, args, dir);
  CHECK(r.code == 2);
  CHECK_MESSAGE(r.err.find(file.filename().string() + ":" + std::to_string(line) + ":") !=
                    std::string::npos,
                r.err);
  for (const std::string& f : fragments) CHECK_MESSAGE(r.err.find(f) != std::string::npos, r.err);
}

constexpr int kElementLine = 13;  // the second [[element]] of jeffcott()
constexpr int kSpeedLine = 7;

}  // namespace

TEST_CASE("rubhb refuses an advancing segment and holds it at [harmonic] freeze_time") {
  const fs::path dir = rub::test::scratch_dir("rub_test_hb_periodic_", "segment");
  const fs::path file = write(
      dir, "segment.toml",
      jeffcott(kConstant,
               "type = \"annular_snub\"\nrotor = \"disk\"\nblades = 3\nclearance = 5.0e-5\n"
               "stiffness = 1.0e6\nprofile = { kind = \"segment\", angle = 1.0, width = 0.8, "
               "taper = 0.15, rate = 4.0e-4 }"));
  refused(dir, file, kElementLine,
          {"element 2", "profile.rate = 0.0004 m/s: the profile advances in time",
           "harmonic balance needs every element periodic in the rotor angle",
           "[harmonic] freeze_time"});
  // rubtm takes it as it is.
  CHECK(run(RUB_RUBTM, {file.string(), "--check"}, dir).code == 0);

  // Held at t = 0.1 s: the segment 40 um in; rubhb says what it froze.
  const fs::path out = dir / "held";
  const Run r = run(RUB_RUBHB, {file.string(), "-o", out.string(), "--set", "harmonic.freeze_time=0.1"},
                    dir);
  CHECK_MESSAGE(r.code == 0, r.err);
  const std::string note = "element 2 (annular_snub): the casing profiles are held at their state "
                           "at t = 0.1 s ([harmonic] freeze_time)";
  CHECK_MESSAGE(r.err.find("rubhb: note: " + note) != std::string::npos, r.err);
  CHECK(slurp(out / "summary.json").find(note) != std::string::npos);
  CHECK(slurp(out / "case.toml").find("freeze_time = 0.1") != std::string::npos);

  // The held case is the case with a fixed segment of that height.
  rub::LoadOptions hb;
  hb.purpose = rub::CasePurpose::harmonic;
  hb.overrides = {"harmonic.freeze_time=0.1"};
  const rub::Case held = rub::load_case(file, hb);
  const rub::Case fixed = rub::load_case_text(
      jeffcott(kConstant,
               "type = \"annular_snub\"\nrotor = \"disk\"\nblades = 3\nclearance = 5.0e-5\n"
               "stiffness = 1.0e6\nprofile = { kind = \"segment\", angle = 1.0, width = 0.8, "
               "taper = 0.15, height = 4.0e-5 }"),
      file, hb);
  CHECK(held.elements[1]->traits().periodic);
  Eigen::VectorXd q(2), v = Eigen::VectorXd::Zero(2), fa(2), fb(2);
  for (double theta : {0.0, 0.5, 1.0, 1.3, 2.0}) {
    q << 8e-5, -3e-5;
    const rub::Instant at{3.0, theta, 280.0, 0.0};
    held.elements[1]->evaluate({at, at}, q, v, nullptr, fa, nullptr, nullptr, nullptr);
    fixed.elements[1]->evaluate({at, at}, q, v, nullptr, fb, nullptr, nullptr, nullptr);
    CHECK(fa.isApprox(fb, 1e-14));
  }
}

TEST_CASE("rubhb refuses a high spot turning at its own speed, a table in time, a fractional "
          "order and a speed that is not constant") {
  const fs::path dir = rub::test::scratch_dir("rub_test_hb_periodic_", "refusals");
  const fs::path spot = write(
      dir, "spot.toml",
      jeffcott(kConstant,
               "type = \"tip_contact\"\nrotor = \"disk\"\nblades = 3\npoints = [{ radius = 0.3 }]\n"
               "clearance = 5.0e-5\nstiffness = 1.0e6\nprofile = { kind = \"high_spot\", "
               "angle = 1.0, width = 0.5, height = 1.0e-4, angular_speed = 2.0 }"));
  refused(dir, spot, kElementLine,
          {"element 2", "profile.angular_speed = 2 rad/s: the profile turns at its own speed"});
  CHECK(run(RUB_RUBHB, {spot.string(), "--check", "--set", "harmonic.freeze_time=0"}, dir).code == 0);

  write(dir, "force.csv", "t,force\n0.0,0.0\n0.1,10.0\n");
  const fs::path table =
      write(dir, "table.toml", jeffcott(kConstant, "type = \"table_force\"\ndof = \"disk.x\"\nfile = \"force.csv\""));
  refused(dir, table, kElementLine,
          {"element 2 (table_force) file: a force tabulated in time is not periodic in the rotor angle"});
  // No frozen state makes sense for a table: freeze_time does not help, nor is it offered.
  refused(dir, table, kElementLine, {"table_force"}, {"--set", "harmonic.freeze_time=0.05"});
  CHECK(run(RUB_RUBHB, {table.string(), "--check"}, dir).err.find("freeze_time") == std::string::npos);

  const fs::path order = write(
      dir, "order.toml",
      jeffcott(kConstant, "type = \"harmonic_force\"\ndof = \"disk.x\"\namplitude = 1.0\norder = 1.5"));
  refused(dir, order, kElementLine,
          {"element 2 (harmonic_force) order = 1.5", "order * nu must be an integer"});
  // Over two revolutions (nu = 2) order 1.5 is periodic; an integer order always is.
  CHECK(run(RUB_RUBHB, {order.string(), "--check", "--set", "harmonic.nu=2"}, dir).code == 0);
  CHECK(run(RUB_RUBHB, {order.string(), "--check", "--set", "element.2.order=2.0"}, dir).code == 0);

  const fs::path ramp = write(
      dir, "ramp.toml",
      jeffcott("schedule = \"ramp\"\nfrom_omega = 200.0\nto_omega = 300.0\nduration = 1.0",
               "type = \"cubic_spring\"\ndof = \"disk.x\"\nk3 = 1.0e12"));
  refused(dir, ramp, kSpeedLine, {"[speed]", "rubhb needs a constant speed"});
  // With a speed range rubhb does not use the schedule; rubtm takes the ramp.
  CHECK(run(RUB_RUBHB, {ramp.string(), "--check", "--set", "harmonic.from_omega=200",
                        "--set", "harmonic.to_omega=300"},
            dir).code == 0);
  CHECK(run(RUB_RUBTM, {ramp.string(), "--check"}, dir).code == 0);
}

namespace {

// Three virtual blades of one point (MC) on the Jeffcott rotor cutting a 72-cell
// liner; `liner_extra` is appended to the liner table.
std::string liner_case(const std::string& liner_extra) {
  return jeffcott(kConstant,
                  "type = \"tip_contact\"\nrotor = \"disk\"\nblades = 3\n"
                  "points = [{ name = \"MC\", radius = 0.3 }]\nclearance = 5.0e-5\n"
                  "blade_law = { kind = \"linear\", stiffness = 1.0e6 }\n"
                  "liner = { cells = 72, depth = 1.0e-3, cut_stiffness = 1.0e7, threshold = 20.0, "
                  "width = 0.01, density = 1200.0, friction_wear = 0.1" +
                      liner_extra + " }");
}

}  // namespace

TEST_CASE("rubhb on a liner frozen at a rubtm wear map: no removal, no wipeout, said once") {
  const fs::path dir = rub::test::scratch_dir("rub_test_hb_periodic_", "liner");
  const fs::path tm = write(dir, "tm.toml", liner_case(""));
  const fs::path worn = dir / "worn";
  const Run t = run(RUB_RUBTM, {tm.string(), "-o", worn.string(), "--quiet"}, dir);
  REQUIRE_MESSAGE(t.code == 0, t.err);
  REQUIRE(fs::exists(worn / "wear.csv"));

  const std::string wear = ", wear_file = \"" + (worn / "wear.csv").string() + "\"";
  const std::string note = "element 2 (tip_contact): the liner is frozen at the wear of " +
                           (worn / "wear.csv").string() +
                           " (element 2, t = 0.1 s): harmonic balance removes nothing and has no "
                           "wipeout; the blade law is the contact law against that surface";
  // frozen = true, or not said: rubhb freezes the liner either way and says so once.
  for (const std::string frozen : {", frozen = true", ""}) {
    const fs::path hb = write(dir, "hb.toml", liner_case(wear + frozen));
    const fs::path out = dir / "hb";
    const Run h = run(RUB_RUBHB, {hb.string(), "-o", out.string()}, dir);
    CHECK_MESSAGE(h.code == 0, h.err);
    const std::string line = "rubhb: note: " + note + "\n";
    const auto at = h.err.find(line);
    CHECK_MESSAGE(at != std::string::npos, h.err);
    CHECK(h.err.find(line, at + 1) == std::string::npos);
    CHECK(slurp(out / "summary.json").find(note) != std::string::npos);
    CHECK(slurp(out / "summary.json").find("\"status\": \"ok\"") != std::string::npos);
  }
  // The frozen liner in the loaded case: what it was given, nothing removed.
  rub::LoadOptions hb;
  hb.purpose = rub::CasePurpose::harmonic;
  const rub::Case c = rub::load_case_text(liner_case(wear), dir / "hb.toml", hb);
  CHECK(c.elements[1]->traits().periodic);

  // A wear.csv that does not match the liner: exit 2 naming the file, line and key.
  struct Bad {
    std::string extra, fragment;
  };
  const std::vector<Bad> bad = {
      {", cells = 36", "is not the centre of cell 0 of 36"},
      {", wear_element = 1", "no wear for element 1 track MC cell 0"},
  };
  for (const Bad& b : bad) {
    std::string text = liner_case(wear + b.extra);
    if (b.extra == ", cells = 36") text.replace(text.find("cells = 72, "), 12, "");
    const fs::path file = write(dir, "bad.toml", text);
    const Run r = run(RUB_RUBHB, {file.string(), "--check"}, dir);
    CHECK(r.code == 2);
    CHECK_MESSAGE(r.err.find("wear.csv:") != std::string::npos, r.err);
    CHECK_MESSAGE(r.err.find("[element 2].liner.wear_file") != std::string::npos, r.err);
    CHECK_MESSAGE(r.err.find(b.fragment) != std::string::npos, r.err);
  }
  // Another point name than the rubtm run's: the track is not in the file.
  std::string renamed = liner_case(wear);
  renamed.replace(renamed.find("name = \"MC\""), 11, "name = \"LE\"");
  const Run r = run(RUB_RUBHB, {write(dir, "renamed.toml", renamed).string(), "--check"}, dir);
  CHECK(r.code == 2);
  CHECK_MESSAGE(r.err.find("track 'MC' is not a contact point of element 2") != std::string::npos,
                r.err);
}
