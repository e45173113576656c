#pragma once
// Case: one TOML case file (DESIGN.md "Case file v1") loaded into a checked
// description of a run: the built LinearModel, the damping and interaction
// elements, the speed schedule, the initial state and the solver and output
// settings. Every key is checked: an unknown key, a wrong type or a value out
// of range is an InputError whose message names the file, line and column, the
// table ("[element 3]"), the key and the constraint. Paths are relative to the
// case file. Every key is documented in data/examples/README.md.
//
// The resolved case (every default filled in, every path absolute, --set
// overrides applied) is kept as TOML text: writing it and loading it again
// gives the same case.

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "rub/elements/element.hpp"
#include "rub/elements/schedule.hpp"
#include "rub/harmonic/options.hpp"
#include "rub/model/linear_model.hpp"
#include "rub/timedomain/marcher.hpp"

namespace rub {

// One output channel of history.csv.
struct Channel {
  enum class Kind { displacement, velocity, probe };
  std::string label;     // column name: "disk.x", "disk.x:v", "element.2:blade3.force"
  Kind kind = Kind::displacement;
  Index dof = -1;        // displacement / velocity: model row
  size_t element = 0;    // probe: index into Case::elements
  size_t probe = 0;      // probe: index into that element's probe_names()
};

// [output]
struct OutputSettings {
  std::filesystem::path dir;       // absolute
  double interval = 0.0;           // s, history.csv row spacing
  std::vector<Channel> channels;   // history.csv columns after t, theta, omega
  bool points = false;             // rubhb: points/NNNN.toml
  std::vector<std::string> fft_channels;  // labels among the channels; empty: no fft.csv
  double fft_start = 0.0;          // s
  double fft_end = 0.0;            // s (resolved: the duration when not given)
  std::string fft_window = "hann"; // hann | none
  double checkpoint_interval = 0.0;  // s of simulated time between checkpoints
  double wear_interval = 0.0;        // s between wear.csv snapshots (0: the end state only)
  std::string hdf5 = "none";         // none | both | only: results.h5 at the end of the run
};

struct Case {
  std::string title;
  std::filesystem::path file;      // the case file, as given
  std::unique_ptr<LinearModel> model;
  std::vector<std::unique_ptr<Element>> damping;     // from [damping]
  std::vector<std::unique_ptr<Element>> elements;    // [[element]] in file order
  std::vector<std::string> element_types;            // their `type`
  std::unique_ptr<SpeedSchedule> schedule;
  Eigen::VectorXd q0, v0;          // [initial], zero by default
  MarcherOptions timedomain;
  double duration = 0.0;           // [timedomain] duration, s (0 when absent)
  // [harmonic], bound to the solver's options; without a speed range in the file
  // from_omega = to_omega = the [speed] omega at t = 0 (one point).
  HarmonicOptions harmonic;
  OutputSettings output;
  std::string resolved;            // the resolved case as TOML text
  // What the case approximates or substitutes without the user asking (one
  // sentence each); the jobs print them once on stderr and list them in
  // summary.json "notes" (rub/cases/run_notes.hpp).
  std::vector<std::string> notes;

  // Damping first, then the [[element]] tables: what the solvers get.
  std::vector<const Element*> all_elements() const;
};

// What the case will be used for: decides which keys are required.
enum class CasePurpose { any, transient, harmonic };

struct LoadOptions {
  std::vector<std::string> removals;     // --unset key, applied before the overrides
  std::vector<std::string> overrides;    // --set key=value, applied in order before checking
  std::filesystem::path output_dir;      // -o: replaces [output] dir when not empty
  CasePurpose purpose = CasePurpose::any;
};

// Loads and checks a case file. Throws InputError (file:line:col, key, constraint).
Case load_case(const std::filesystem::path& file, const LoadOptions& options = {});
// The same from text; `file` names it in messages and anchors relative paths.
Case load_case_text(const std::string& text, const std::filesystem::path& file,
                    const LoadOptions& options = {});

// Writes case.resolved as `case.toml` into dir (created when missing); returns the path.
std::filesystem::path write_resolved_case(const Case& c, const std::filesystem::path& dir);

}  // namespace rub
