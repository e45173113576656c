// rubstudy: parametric studies and threshold searches over rub cases (issue 14).
// The study layer lives in libs/cases (rub/cases/study*.hpp); this is its
// command line.
#include <unistd.h>

#include <atomic>
#include <boost/program_options.hpp>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "rub/cases/case.hpp"
#include "rub/cases/results_h5.hpp"
#include "rub/cases/study.hpp"
#include "rub/cases/study_run.hpp"
#include "rub/cases/study_threshold.hpp"
#include "rub/cases/version.hpp"
#include "rub/model/error.hpp"

namespace po = boost::program_options;

namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_stop_signal(int) { g_stop.store(true); }

void print_help(const po::options_description& options) {
  std::cout
      << "Usage: rubstudy STUDY.toml [options]\n"
         "       rubstudy collect STUDY.toml [-o DIR]\n"
         "       rubstudy h5 OUTDIR... [--hdf5-only]   (results.h5 of rubtm/rubhb/study folders)\n\n"
         "Runs a parametric study: a base case and parameters over its keys (the dotted\n"
         "paths of --set) as a [grid], a [list] or a [sample] (lhs | random, seeded).\n"
         "Each case runs rubtm or rubhb in this process into DIR/cases/NNNN (results\n"
         "and the resolved case.toml); its row (parameters, [[metric]] values, exit\n"
         "status, status, message, wall time) goes to DIR/cases/NNNN/study_row.csv when\n"
         "the case is complete, and all rows to DIR/study.csv.\n\n"
      << options
      << "\nScale-out: run the shards anywhere that sees DIR, then merge:\n"
         "  parallel rubstudy study.toml -q --shard {}/4 ::: 1 2 3 4 && rubstudy collect study.toml\n"
         "  sbatch --array=1-4 scripts/cluster/rubstudy.sbatch study.toml   (see scripts/cluster/)\n"
         "Threshold: rubstudy study.toml --find-threshold element.2.clearance bisects the key\n"
         "over [threshold] range to the onset of its criterion (KEY1,KEY2,...: several keys\n"
         "set to the same value); with [[design]] tables the\n"
         "designs are ranked (DIR/thresholds.csv; every probe in DIR/threshold/DESIGN/pNN).\n\n"
         "Exit status: 0 done (failed cases are recorded in study.csv), 1 collect found\n"
         "cases without results, 2 bad input, 130 interrupted (rerun with --resume).\n"
         "Study keys: data/examples/README.md \"Study files\".\n";
}

int dry_run(const rub::Study& s, std::pair<size_t, size_t> shard) {
  int status = 0;
  std::cout << "# " << s.cases.size() << " cases of " << s.file.string() << " ("
            << (s.program == rub::StudyProgram::rubtm ? "rubtm" : "rubhb") << " on "
            << s.base_case.string() << ") into " << s.output.string() << "\n";
  std::cout << "case";
  for (const auto& k : s.keys) std::cout << "," << k;
  std::cout << ",check\n";
  for (const auto& c : s.cases) {
    if (!rub::in_shard(c.index, shard)) continue;
    std::cout << c.id;
    for (const auto& v : c.values) std::cout << "," << v;
    rub::LoadOptions load;
    load.overrides = s.case_sets(c);
    load.removals = s.unsets;
    load.output_dir = s.case_dir(c);
    load.purpose = s.program == rub::StudyProgram::rubtm ? rub::CasePurpose::transient
                                                         : rub::CasePurpose::harmonic;
    try {
      rub::load_case(s.base_case, load);
      std::cout << ",valid\n";
    } catch (const rub::InputError& e) {
      std::cout << ",error\n";
      std::cerr << "rubstudy: case " << c.id << ": " << e.what() << "\n";
      status = 2;
    }
  }
  return status;
}

int run(const po::variables_map& vm) {
  const bool quiet = vm.count("quiet") > 0;
  const std::filesystem::path out = vm.count("output") ? vm["output"].as<std::string>() : "";
  const rub::Study s = rub::read_study(vm["study"].as<std::string>(), out);
  std::pair<size_t, size_t> shard{1, 1};
  if (vm.count("shard")) shard = rub::parse_shard(vm["shard"].as<std::string>());

  if (vm.count("collect")) {
    const rub::CollectSummary c = rub::collect_study(s);
    if (!quiet || !c.missing.empty())
      std::cerr << "rubstudy: collected " << c.rows << " of " << s.cases.size() << " cases into "
                << (s.output / "study.csv").string() << "\n";
    if (!c.missing.empty()) {
      std::cerr << "rubstudy: cases without results:";
      for (size_t i = 0; i < c.missing.size() && i < 20; ++i) std::cerr << " " << c.missing[i];
      if (c.missing.size() > 20) std::cerr << " ...";
      std::cerr << " (run them with --resume)\n";
      return 1;
    }
    return 0;
  }
  if (vm.count("dry-run")) return dry_run(s, shard);

  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  const bool progress = !quiet && isatty(STDERR_FILENO);

  if (vm.count("find-threshold")) {
    const std::string key = vm["find-threshold"].as<std::string>();
    rub::ThresholdOptions options;
    options.resume = vm.count("resume") > 0;
    options.progress = progress;
    options.stop = &g_stop;
    const auto results = rub::find_thresholds(s, key, options);
    if (g_stop.load()) {
      std::cerr << "rubstudy: interrupted; rerun with --resume to continue\n";
      return 130;
    }
    bool all_found = true;
    for (const auto& r : results) {
      all_found = all_found && r.found;
      if (r.found)
        std::printf("%s: %s threshold = %.10g (bracket [%.10g, %.10g], %zu probes)%s\n",
                    r.design.c_str(), key.c_str(), r.threshold, r.lower, r.upper, r.probes.size(),
                    r.rank ? (", rank " + std::to_string(r.rank)).c_str() : "");
      else
        std::printf("%s: no threshold: %s\n", r.design.c_str(), r.message.c_str());
    }
    if (!quiet)
      std::cerr << "rubstudy: every probe in " << (s.output / "threshold").string() << "; "
                << (s.output / "thresholds.csv").string() << "\n";
    return all_found ? 0 : 1;
  }

  if (s.cases.empty()) throw rub::InputError(s.file.string() + ": no cases ([grid], [list] or [sample])");
  rub::StudyRunOptions options;
  options.shard = shard;
  options.resume = vm.count("resume") > 0;
  options.progress = progress;
  options.stop = &g_stop;
  const rub::StudyRunSummary r = rub::run_study(s, options);
  if (r.interrupted) {
    std::cerr << "rubstudy: interrupted after " << r.ran << " cases; rerun with --resume\n";
    return 130;
  }
  if (!quiet || r.failed > 0) {
    std::cerr << "rubstudy: " << r.selected << " cases";
    if (shard.second > 1) std::cerr << " (shard " << shard.first << "/" << shard.second << ")";
    std::cerr << ": " << r.ran << " ran, " << r.skipped << " complete already, " << r.failed
              << " failed, in " << r.wall_time_s << " s; ";
    if (r.busy > 0)
      std::cerr << r.busy << " being run by another worker, left to it; merge with rubstudy collect "
                << "when it has finished\n";
    else if (shard.second > 1) std::cerr << "merge the shards with rubstudy collect\n";
    else std::cerr << (s.output / "study.csv").string() << "\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("Options");
  // clang-format off
  options.add_options()
    ("help,h", "show this help and exit")
    ("version", "print the version and exit")
    ("output,o", po::value<std::string>(), "study folder (replaces the study's `output`)")
    ("dry-run", "list the cases (and check that each loads) without running them")
    ("shard", po::value<std::string>(), "run only the K-th of N slices of the cases: --shard K/N (1-based)")
    ("resume", "skip the cases (and threshold probes) that are complete")
    ("find-threshold", po::value<std::string>(), "bisect KEY over [threshold] range to its criterion's onset")
    ("hdf5-only", "rubstudy h5: remove the CSV tables once results.h5 is written")
    ("quiet,q", "no progress and no messages on success");
  // clang-format on
  po::options_description hidden;
  hidden.add_options()("positional", po::value<std::vector<std::string>>());
  po::options_description all;
  all.add(options).add(hidden);
  po::positional_options_description positional;
  positional.add("positional", -1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "rubstudy: " << e.what() << " (see rubstudy --help)\n";
    return 2;
  }
  if (vm.count("help")) {
    print_help(options);
    return 0;
  }
  if (vm.count("version")) {
    std::cout << "rubstudy " << rub::version_string() << "\n";
    return 0;
  }
  std::vector<std::string> args;
  if (vm.count("positional")) args = vm["positional"].as<std::vector<std::string>>();
  if (!args.empty() && args[0] == "h5") {
    if (args.size() < 2) {
      std::cerr << "rubstudy h5: expected one or more output folders\n";
      return 2;
    }
    try {
      for (size_t i = 1; i < args.size(); ++i) {
        const auto tables = rub::write_results_h5(args[i], vm.count("hdf5-only") > 0);
        if (tables.empty()) throw rub::InputError(args[i] + ": no history.csv, frf.csv, wear.csv or study.csv");
        if (!vm.count("quiet")) {
          std::cerr << "rubstudy: " << (std::filesystem::path(args[i]) / "results.h5").string() << " from";
          for (const auto& t : tables) std::cerr << " " << t.string();
          std::cerr << "\n";
        }
      }
    } catch (const rub::InputError& e) {
      std::cerr << "rubstudy: error: " << e.what() << "\n";
      return 2;
    }
    return 0;
  }
  if (!args.empty() && args[0] == "collect") {
    vm.emplace("collect", po::variable_value());
    args.erase(args.begin());
  }
  if (args.size() != 1) {
    std::cerr << "rubstudy: expected one study file (see rubstudy --help)\n";
    return 2;
  }
  vm.emplace("study", po::variable_value(args[0], false));
  try {
    return run(vm);
  } catch (const rub::InputError& e) {
    std::cerr << "rubstudy: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rubstudy: failed: " << e.what() << "\n";
    return 1;
  }
}
