#pragma once
// rubcms's job: an FE model in (a CalculiX deck run through ccx, CalculiX
// matrices, or MTX/DMIG/OP4 matrices with a DOF map), a Craig-Bampton reduced
// model out (M.mtx, K.mtx, dofs.csv: the v1 model contract that rubtm and rubhb
// load; K1.mtx for a two-speed model) with report.json: the full and reduced
// frequencies, the static boundary-flexibility check, the interface modes, the
// boundary nodes' positions, the timings and the peak memory.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rub::cms {

struct CmsOptions {
  std::filesystem::path input;            // .inp | .sti/.mas/.dof | .mtx/.op4/.pch (mass)
  std::filesystem::path stiffness;        // matrix input: the stiffness file
  std::filesystem::path dofs;             // matrix input: DOF-map CSV
  std::string mass_name, stiffness_name;  // DMIG/OP4 matrix names
  std::filesystem::path deck;             // .sti input: a deck for node sets and coordinates
  std::vector<std::string> boundary;      // "NODES[@PARTITION]" groups
  int modes = -1;                         // m >= 0
  std::filesystem::path output;
  std::string units = "si";               // si | mm (deck in mm, t, s, N: written in SI)
  std::string modes_partition = "other";  // partition of q1..qm
  int compare = 20;                       // lowest frequencies compared, full vs reduced
  double shift_hz = 0.0;                  // interface shift: sigma = sign (2 pi f)^2
  std::optional<double> speed;            // rad/s: two-speed model (K1 at this speed)
  std::optional<double> check_speed;      // rad/s: a middle speed checked against ccx there
  std::vector<double> axis = {0, 0, 0, 0, 0, 1};
  std::vector<std::string> elsets;        // centrifugal load sets; empty: the section sets
  double degenerate_gap = 1e-4;
  bool keep_job = false;
  bool shapes = false;                    // shapes.csv: boundary rows of full and reduced modes
  bool plot = false;
  bool quiet = false;
  std::string ccx = "ccx";
  std::filesystem::path scripts;          // folder of rubplot.py (for --plot)
};

// Runs the job; returns the exit status (0). Throws InputError for bad input
// (exit 2) and std::exception for a failed analysis (exit 1).
int run_cms(const CmsOptions& options);

}  // namespace rub::cms
