#pragma once
// Running CalculiX for rubcms: a matrix-storage job written from a deck's model
// definition (its lines before the first *STEP), optionally after a
// prestressing static step with a centrifugal load (*STATIC, NLGEOM, CENTRIF;
// the static displacements are read back too), or on the mesh moved to other
// node coordinates (a later *NODE block overrides the deck's), run by `ccx` in a
// job folder, and its .sti/.mas/.dof read back.
//
// The job folder holds the job deck and symbolic links to the deck's *INCLUDE
// files (ccx opens includes relative to its working directory, so the links
// mirror the paths as written), so nothing is written next to the user's deck.

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rub/model/calculix.hpp"

namespace rub::cms {

struct Centrifugal {
  double omega = 0.0;                                  // rad/s
  std::vector<double> axis = {0, 0, 0, 0, 0, 1};       // point and direction, deck units
  std::vector<std::string> elsets;                     // element sets loaded (ELSET names)
};

struct CcxJob {
  std::filesystem::path folder;      // where the job runs (created)
  std::string name = "rubcms";       // job name: folder/name.inp, .sti, ...
  std::optional<Centrifugal> prestress;
  // Node coordinates that replace the deck's (deck units), e.g. a deformed mesh; empty: none.
  std::map<long long, Eigen::Vector3d> coordinates;
  std::string ccx = "ccx";           // the executable (searched on PATH)
};

struct CcxRun {
  CalculixMatrices matrices;
  double seconds = 0.0;              // wall time of ccx
  double cpu_seconds = 0.0;          // its CPU time (user + system)
  double peak_rss_mb = 0.0;          // its peak resident memory
  double read_seconds = 0.0, read_cpu_seconds = 0.0;  // reading the matrices back
  // With a prestress: the static displacement of every node at the end of the
  // static step (deck units), as ccx printed it (7 digits).
  std::map<long long, Eigen::Vector3d> displacements;
};

// Writes the job, runs ccx and reads its matrices. A ccx that cannot be started,
// exits non-zero, prints *ERROR or writes no matrices is an InputError carrying
// its *ERROR lines and the log's path.
CcxRun run_matrix_storage(const CalculixDeck& deck, const CcxJob& job);

}  // namespace rub::cms
