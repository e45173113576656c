#pragma once
// contacts.csv writer of the transient job (private to libs/cases): the number
// of contacts per revolution of every element with several contact points (the
// ContactPoints capability: a tip-contact stage, an annular snub), the paper's
// Fig 13 ("secondary casing rubs near resonance": more contacts per revolution
// than blades).
//
// Fed at every accepted step (not at output intervals: a contact can be shorter
// than an output interval). A contact is an onset, a point going from open to
// in contact between two accepted steps; the marcher keeps steps in which a
// point opens or closes short (dt_event), so onsets are not missed.
// Revolution r of the rotor covers |theta - theta(0)| in [2 pi r, 2 pi (r + 1)); its
// boundaries are located by linear interpolation of theta within the step.
// Rows (one per element and completed revolution, the last partial revolution
// at the end of the run):
//   element,revolution,t_start,t_end,contacts,points
// element: the element's number as in the case file (1-based); contacts: onsets
// in the revolution; points: distinct contact points that touched in it (a point
// already in contact at the revolution's start counts as touching).
// Restart: checkpoint() / resume() carry the counts over a checkpoint. The
// state file holds the records of the last two checkpoints (written atomically
// before checkpoint.bin), so a run killed between the two renames restarts from
// the checkpoint.bin it left with the record of the same time.
// The CSV is a RowFile (rub/cases/output_folder.hpp): whole rows only.

#include <filesystem>
#include <string>
#include <vector>

#include "rub/cases/case.hpp"
#include "rub/cases/output_folder.hpp"
#include "rub/elements/contact_points.hpp"
#include "rub/timedomain/marcher.hpp"

namespace rub::detail {

class ContactsWriter {
 public:
  // Finds the elements with the ContactPoints capability; none: writes nothing.
  ContactsWriter(const Case& c, std::filesystem::path file);
  ContactsWriter(const ContactsWriter&) = delete;
  ContactsWriter& operator=(const ContactsWriter&) = delete;

  bool active() const { return !groups_.empty(); }
  // A fresh file with its header; the contact states at t = 0.
  void start(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0, const Marcher& marcher);
  void on_step(const MarchPoint& from, const MarchPoint& to, const Marcher& marcher);
  // Writes the revolution in progress (t_end: the last step) and flushes the file.
  void finish();
  // Flushes and writes the counting state to `state_file` (beside the job's
  // checkpoint, for the marcher at time t).
  void checkpoint(const std::filesystem::path& state_file, double t);
  // Continues from a checkpoint's state file written at time t (truncating the
  // CSV to the size it records). Throws InputError when it does not match.
  void resume(const std::filesystem::path& state_file, double t);

 private:
  struct Group {
    size_t element = 0;         // index into Case::elements
    size_t marcher_index = 0;   // index into the marcher's elements
    const ContactPoints* points = nullptr;
    Eigen::VectorXd q, v;
    std::vector<unsigned char> now, before, touched;
    long contacts = 0;
  };
  void sample(const Step& step, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
              const Marcher& marcher, bool count);
  void write_revolution(double t_end);

  const Case& case_;
  std::filesystem::path file_;
  RowFile out_;
  std::vector<double> previous_;  // the record of the checkpoint before the last one
  std::vector<Group> groups_;
  double theta0_ = 0.0, t_start_ = 0.0, t_last_ = 0.0;
  long revolution_ = 0;
  std::string line_;
};

}  // namespace rub::detail
