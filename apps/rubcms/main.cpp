// rubcms: Craig-Bampton reduction of an FE model into a rub model (M.mtx,
// K.mtx, dofs.csv, report.json). The job lives in cms_job.cpp; this file is the
// command line.
#include <boost/program_options.hpp>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "cms_job.hpp"
#include "rub/cases/version.hpp"
#include "rub/model/error.hpp"

namespace po = boost::program_options;

namespace {

std::vector<double> parse_numbers(const std::string& text, const char* option) {
  std::vector<double> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0') throw rub::InputError(std::string(option) + " " + text + ": expected numbers separated by commas");
    out.push_back(v);
  }
  return out;
}

constexpr const char* kUsage = R"(usage: rubcms INPUT --boundary NODES --modes M -o OUTDIR [options]

Craig-Bampton reduction of a finite-element model onto boundary nodes (blade-tip
contact nodes) and M fixed-interface modes, written as a rub model: M.mtx, K.mtx,
dofs.csv (load them in a case's [model] table) and report.json (full and reduced
frequencies, static boundary-flexibility check, timings, peak memory).

INPUT is one of
  deck.inp          a CalculiX deck: rubcms runs ccx on a matrix-storage step made
                    from the deck's model definition (its lines before the first *STEP)
  job.sti           CalculiX matrices already written (job.sti, job.mas, job.dof)
  M.mtx|.op4|.pch   a mass matrix, with --stiffness FILE and --dofs CSV (as a case's [model])

NODES is a comma list of node ids (or names of a DOF map) and node-set names of the
deck (a one-node set names its node in the reduced model: Physical Point "b01le" of
gmsh -> DOFs b01le.x, b01le.y, b01le.z); NODES@PARTITION puts them in a partition
(blade1, rotor, casing, other). --boundary may be repeated (one per blade).

)";

}  // namespace

int main(int argc, char** argv) {
  rub::cms::CmsOptions o;
  po::options_description options("Options");
  // clang-format off
  options.add_options()
    ("help,h", "show this help and exit")
    ("version", "print the version and exit")
    ("boundary,b", po::value<std::vector<std::string>>()->composing(), "boundary nodes: NODES[@PARTITION] (repeatable)")
    ("modes,m", po::value<int>(), "fixed-interface modes kept (0: Guyan)")
    ("output,o", po::value<std::string>(), "output folder")
    ("stiffness", po::value<std::string>(), "matrix input: the stiffness file (.mtx, .op4, .pch)")
    ("dofs", po::value<std::string>(), "matrix input: the DOF-map CSV (index,node,component,partition)")
    ("mass-name", po::value<std::string>(), "DMIG/OP4 name of the mass matrix")
    ("stiffness-name", po::value<std::string>(), "DMIG/OP4 name of the stiffness matrix")
    ("deck", po::value<std::string>(), ".sti input: the deck, for node sets and node coordinates")
    ("units", po::value<std::string>()->default_value("si"), "si, or mm: the deck is in mm, t, s, N (rubcms writes SI: m, kg, s, N)")
    ("modes-partition", po::value<std::string>()->default_value("other"), "partition of the generalised coordinates q1..qM")
    ("compare", po::value<int>()->default_value(20), "number of lowest frequencies compared, full vs reduced")
    ("shift-hz", po::value<double>()->default_value(0.0), "first shift of the interface eigenproblem, Hz (negative: below zero)")
    ("speed", po::value<double>(), "deck input: top speed, rad/s: a two-speed model (K1.mtx, centrifugal prestress by ccx)")
    ("check-speed", po::value<double>(), "deck input: a middle speed, rad/s, where the square-law model is held against ccx")
    ("axis", po::value<std::string>()->default_value("0,0,0,0,0,1"), "rotation axis: point and direction x0,y0,z0,dx,dy,dz (deck units)")
    ("elset", po::value<std::vector<std::string>>()->composing(), "element set of the centrifugal load (repeatable; default: the deck's section sets)")
    ("degenerate-gap", po::value<double>()->default_value(1e-4), "relative gap of interface frequencies below which the cut is in a degenerate pair (warning)")
    ("shapes", "also write shapes.csv: the boundary DOFs of the full and reduced modes")
    ("keep-job", "keep the ccx job folder (OUTDIR/ccx)")
    ("ccx", po::value<std::string>()->default_value("ccx"), "the CalculiX executable")
    ("plot", "draw full vs reduced frequencies (OUTDIR/plots/frequencies.png, scripts/models/plot_cms.py)")
    ("quiet,q", "no messages on success");
  // clang-format on
  po::options_description hidden;
  hidden.add_options()("input", po::value<std::string>());
  po::options_description all;
  all.add(options).add(hidden);
  po::positional_options_description positional;
  positional.add("input", 1);
  po::variables_map vm;
  try {
    po::store(po::command_line_parser(argc, argv).options(all).positional(positional).run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    std::cerr << "rubcms: " << e.what() << " (see rubcms --help)\n";
    return 2;
  }
  if (vm.count("help")) {
    std::cout << kUsage << options << "\n";
    return 0;
  }
  if (vm.count("version")) {
    std::cout << "rubcms " << rub::version_string() << "\n";
    return 0;
  }
  try {
    if (!vm.count("input")) throw rub::InputError("no INPUT given (see rubcms --help)");
    o.input = vm["input"].as<std::string>();
    if (vm.count("boundary")) o.boundary = vm["boundary"].as<std::vector<std::string>>();
    if (vm.count("modes")) o.modes = vm["modes"].as<int>();
    if (vm.count("output")) o.output = vm["output"].as<std::string>();
    if (vm.count("stiffness")) o.stiffness = vm["stiffness"].as<std::string>();
    if (vm.count("dofs")) o.dofs = vm["dofs"].as<std::string>();
    if (vm.count("mass-name")) o.mass_name = vm["mass-name"].as<std::string>();
    if (vm.count("stiffness-name")) o.stiffness_name = vm["stiffness-name"].as<std::string>();
    if (vm.count("deck")) o.deck = vm["deck"].as<std::string>();
    o.units = vm["units"].as<std::string>();
    o.modes_partition = vm["modes-partition"].as<std::string>();
    o.compare = vm["compare"].as<int>();
    o.shift_hz = vm["shift-hz"].as<double>();
    if (vm.count("speed")) o.speed = vm["speed"].as<double>();
    if (vm.count("check-speed")) o.check_speed = vm["check-speed"].as<double>();
    o.axis = parse_numbers(vm["axis"].as<std::string>(), "--axis");
    if (vm.count("elset")) o.elsets = vm["elset"].as<std::vector<std::string>>();
    o.degenerate_gap = vm["degenerate-gap"].as<double>();
    o.shapes = vm.count("shapes") > 0;
    o.keep_job = vm.count("keep-job") > 0;
    o.ccx = vm["ccx"].as<std::string>();
    o.plot = vm.count("plot") > 0;
    o.quiet = vm.count("quiet") > 0;
    const char* scripts = std::getenv("RUB_SCRIPTS");
    o.scripts = scripts ? scripts : RUB_SCRIPTS_DIR;
    return rub::cms::run_cms(o);
  } catch (const rub::InputError& e) {
    std::cerr << "rubcms: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rubcms: failed: " << e.what() << "\n";
    return 1;
  }
}
