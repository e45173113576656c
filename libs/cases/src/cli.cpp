#include "rub/cases/cli.hpp"

#include <unistd.h>

#include <atomic>
#include <boost/program_options.hpp>
#include <csignal>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "rub/cases/case.hpp"
#include "rub/cases/harmonic_job.hpp"
#include "rub/cases/point_file.hpp"
#include "rub/cases/transient_job.hpp"
#include "rub/cases/version.hpp"
#include "rub/elements/element_reference.hpp"
#include "rub/elements/factory.hpp"
#include "rub/model/error.hpp"

namespace po = boost::program_options;

namespace rub {
namespace {

std::atomic<bool> g_stop{false};

extern "C" void on_stop_signal(int) { g_stop.store(true); }

const char* name_of(App app) { return app == App::rubtm ? "rubtm" : "rubhb"; }

void print_help(App app, const po::options_description& options) {
  const char* name = name_of(app);
  std::cout << "Usage: " << name << " CASE.toml [options]\n\n";
  if (app == App::rubtm)
    std::cout << "Transient run of a rub case: adaptive implicit time marching of the reduced\n"
                 "model with its non-linear elements. Writes history.csv, summary.json,\n"
                 "case.toml (and fft.csv when [output] fft_channels is set) to the output\n"
                 "folder.\n\n";
  else
    std::cout << "Steady-state run of a rub case: multi-harmonic balance with continuation\n"
                 "over speed. Writes frf.csv, summary.json, case.toml to the output folder.\n\n";
  std::cout << options << "\n";
  std::cout << "--set takes a dotted key path and a TOML value (a bare word is a string):\n"
               "  timedomain.dt_max=1e-5   element.2.clearance=2e-4 (or element[2].clearance;\n"
               "  elements count from 1)   speed.schedule=ramp   output.channels='[\"disk.x\"]'\n"
               "--unset removes a key, e.g. to switch a ramp case to one speed:\n"
               "  --set speed.schedule=constant --set speed.hz=50 --unset speed.from_hz\n"
               "  --unset speed.to_hz --unset speed.duration\n\n";
  std::cout << "Exit status: 0 done, 1 analysis failed, 2 bad input";
  if (app == App::rubtm) std::cout << ", 130 interrupted";
  std::cout << ".\n\nExample:\n  " << name
            << " data/examples/jeffcott_snub.toml --check\n  " << name
            << " data/examples/jeffcott_snub.toml -o out/run1 --set timedomain.duration=0.5\n";
  if (app == App::rubtm)
    std::cout << "  rubtm data/examples/jeffcott_snub.toml --restart out/run1   "
                 "(continue an interrupted run)\n";
}

// The resolved case without its comment lines, to compare two resolutions.
std::string strip_comments(const std::string& text) {
  std::istringstream in(text);
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("#", 0) != 0) out += line + "\n";
  return out;
}

// --list-elements [TYPE] [--markdown]: the element reference from the declarations.
// TYPE may also come as the positional argument (--list-elements annular_snub).
int list_elements(const char* name, const po::variables_map& vm) {
  std::string type = vm["list-elements"].as<std::string>();
  if (type.empty() && vm.count("case")) type = vm["case"].as<std::string>();
  try {
    if (!vm.count("markdown")) {
      std::cout << element_reference_text(type);
    } else if (type.empty()) {
      std::cout << element_reference_markdown();
    } else if (type == "damping" || type == "[damping]") {
      std::cout << table_markdown(damping_declaration());
    } else if (const ElementDeclaration* d = find_element_declaration(type)) {
      std::cout << table_markdown(d->table);
    } else {
      element_reference_text(type);  // throws the unknown-type error
    }
  } catch (const InputError& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

// SIGINT and SIGTERM set g_stop from the start of a run (before the case is
// loaded), so that a signal at any moment ends the run cleanly.
class StopSignals {
 public:
  StopSignals() {
    g_stop.store(false);
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

int run(App app, const po::variables_map& vm, const std::vector<std::string>& sets) {
  const char* name = name_of(app);
  std::optional<StopSignals> signals;  // rubtm only: rubhb keeps the default (it cannot stop yet)
  if (app == App::rubtm) signals.emplace();
  LoadOptions load;
  load.overrides = sets;
  if (vm.count("unset")) load.removals = vm["unset"].as<std::vector<std::string>>();
  load.purpose = app == App::rubtm ? CasePurpose::transient : CasePurpose::harmonic;
  std::filesystem::path restart;
  if (vm.count("restart")) {
    restart = vm["restart"].as<std::string>();
    if (vm.count("output")) throw InputError("--restart OUTDIR and -o cannot be given together");
    load.output_dir = restart;
  } else if (vm.count("output")) {
    load.output_dir = vm["output"].as<std::string>();
  }
  const Case c = load_case(vm["case"].as<std::string>(), load);
  if (vm.count("seed")) {
    // Check the seed against the model now, so that --check reports it too.
    const std::filesystem::path seed = vm["seed"].as<std::string>();
    Eigen::VectorXd q, v;
    seed_state(read_point_file(seed), c.model->dofs(), seed, &q, &v);
  }

  if (vm.count("check")) {
    std::cout << c.resolved;
    if (!vm.count("quiet"))
      std::cerr << name << ": " << c.file.string() << ": the case is valid (nothing was run)\n";
    return 0;
  }
  if (app == App::rubhb) {
    HarmonicJobOptions job;
    job.quiet = vm.count("quiet") > 0;
    job.progress = !job.quiet && isatty(STDOUT_FILENO);
    const HarmonicJobResult result = run_harmonic_job(c, job);
    if (!job.quiet || result.exit_code != 0) {
      std::ostream& out = result.exit_code == 0 ? std::cout : std::cerr;
      out << name << ": " << result.summary.brief() << "; results in " << c.output.dir.string()
          << "\n";
    }
    return result.exit_code;
  }

  TransientJobOptions job;
  job.quiet = vm.count("quiet") > 0;
  job.progress = !job.quiet && isatty(STDOUT_FILENO);
  if (vm.count("seed")) job.seed = vm["seed"].as<std::string>();
  if (!restart.empty()) {
    if (vm.count("seed")) throw InputError("--seed and --restart cannot be given together");
    job.restart = true;
    std::ifstream in(restart / "case.toml");
    if (!in) throw InputError((restart / "case.toml").string() + ": no case.toml to restart from");
    std::ostringstream s;
    s << in.rdbuf();
    if (strip_comments(s.str()) != strip_comments(c.resolved))
      throw InputError((restart / "case.toml").string() +
                       ": the resolved case differs from the one this run was started with "
                       "(restart with the same case file and --set and --unset options)");
  }
  job.stop = &g_stop;
  const TransientJobResult result = run_transient_job(c, job);
  if (!job.quiet || result.exit_code != 0) {
    std::ostream& out = result.exit_code == 0 ? std::cout : std::cerr;
    out << name << ": " << result.summary.status;
    if (!result.summary.message.empty()) out << ": " << result.summary.message;
    if (result.exit_code != 1 || std::filesystem::exists(c.output.dir / "summary.json"))
      out << "; results in " << c.output.dir.string();
    out << "\n";
  }
  return result.exit_code;
}

}  // namespace

int run_cli(App app, int argc, const char* const* argv) {
  const char* name = name_of(app);
  po::options_description options("Options");
  // clang-format off
  options.add_options()
    ("help,h", "show this help and exit")
    ("version", "print the version and exit")
    ("check", "validate the case, print the resolved case (every default filled in) and run nothing")
    ("set", po::value<std::vector<std::string>>()->composing(),
     "override a case key: --set key=value (repeatable, applied in order before checking)")
    ("unset", po::value<std::vector<std::string>>()->composing(),
     "remove a case key or an [[element]]: --unset speed.duration, --unset element.3 "
     "(repeatable, applied before the --set options)")
    ("output,o", po::value<std::string>(), "output folder (replaces [output] dir)")
    ("quiet,q", "no progress and no messages on success")
    ("list-elements", po::value<std::string>()->implicit_value(""),
     "print every element type (and [damping]) with its keys, or only TYPE: "
     "--list-elements [TYPE], no case file needed")
    ("markdown", "with --list-elements: print the Markdown of data/examples/README.md");
  if (app == App::rubtm)
    options.add_options()
      ("seed", po::value<std::string>(), "start from a harmonic-balance point file (points/NNNN.toml) at t = 0")
      ("restart", po::value<std::string>(), "continue the interrupted run in OUTDIR from its checkpoint");
  // clang-format on
  po::options_description hidden;
  hidden.add_options()("case", po::value<std::string>());
  po::options_description all;
  all.add(options).add(hidden);
  po::positional_options_description positional;
  positional.add("case", 1);

  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << name << ": " << e.what() << " (see " << name << " --help)\n";
    return 2;
  }
  if (vm.count("help")) {
    print_help(app, options);
    return 0;
  }
  if (vm.count("version")) {
    std::cout << name << " " << version_string() << "\n";
    return 0;
  }
  if (vm.count("list-elements")) return list_elements(name, vm);
  if (!vm.count("case")) {
    std::cerr << name << ": no case file given (see " << name << " --help)\n";
    return 2;
  }
  std::vector<std::string> sets;
  if (vm.count("set")) sets = vm["set"].as<std::vector<std::string>>();
  try {
    return run(app, vm, sets);
  } catch (const InputError& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << name << ": failed: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace rub
