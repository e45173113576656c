#pragma once
// The Element contract: one element library serves both solvers (DESIGN.md).
//
// An element is immutable after construction. Its parameters live in the
// element; what evolves (liner cell depths, peak blade deflection, ...) lives in
// a History that the caller owns. evaluate() follows the return-mapping pattern
// of FE material routines: committed history in, trial history out; the caller
// commits the trial only when it accepts the step. Jacobians are nullable, as in
// Ceres' CostFunction: a null pointer means "not wanted", and the force is the
// same whether or not they are asked for.
//
// Sign convention: `force` is the force the element applies ON the structure at
// its dofs() (the f of paper eq (1), on the right-hand side). dfdq = d force/d q,
// dfdv = d force/d v; a spring to ground has force = -k q and dfdq = -k.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rub {

using Index = Eigen::Index;
using ConstVec = Eigen::Ref<const Eigen::VectorXd>;
using Vec = Eigen::Ref<Eigen::VectorXd>;
using Mat = Eigen::Ref<Eigen::MatrixXd>;
using Triplet = Eigen::Triplet<double>;

// Rotor angle and speed at time t: theta is the exact integral of the schedule.
struct Instant {
  double t = 0.0;          // s
  double theta = 0.0;      // rad, rotor angle (positive about +z)
  double omega = 0.0;      // rad/s
  double omega_dot = 0.0;  // rad/s^2
};

// The path an element moves along: from the committed state to the trial state.
struct Step {
  Instant from, to;
};

// ok; retry: this step is too long for the element (a table left, a cell
// skipped, a non-finite value) -- the solver halves it; fatal: input that can
// never work. Nothing throws through a Newton iteration.
enum class Status { ok, retry, fatal };

// How a linear element's matrices change with the rotor speed W (issue 16 item 3).
// Declared by the element, never guessed: LinearStructure (libs/structure), the one
// classification both solvers use, reads it, and stops on an element declared
// `none` whose linear_matrices() change with W (debug builds: at every speed used).
enum class SpeedDependence : unsigned char {
  none,       // linear_matrices(W) the same at every W: folded once
  exact,      // change with W; evaluate() is exact at the step's W and W' (gyroscopics)
  refreshed,  // change with W; solvers take linear_matrices(W) at their reference
              // speed (each HB point, the marcher's refreshes): damping from K(W)
};

struct Traits {
  bool linear = false;             // f = -C(omega) v - K(omega) q: see linear_matrices()
  SpeedDependence speed = SpeedDependence::none;  // linear elements: see above
  bool uses_velocity = false;      // dfdv may be non-zero
  bool has_history = false;        // initial_history() is non-null
  bool smooth = true;              // C1 in q and v (false: piecewise; solvers limit steps)
  bool state_independent = false;  // an external load p(t): force depends on the Instant only
  // Periodic in the rotor angle: at a constant speed W the force depends on t only
  // through theta = W t, with period 2 pi (harmonic balance samples one period).
  // false: it moves in time on its own (an advancing casing, a table in time, wear);
  // such an element says which key makes it so (periodicity.hpp) and rubhb refuses
  // it or holds it frozen (issue 16 item 4).
  bool periodic = true;
};

// Evolving quantities of one element. Owned by the caller, never by the element.
class History {
 public:
  virtual ~History() = default;
  virtual std::unique_ptr<History> clone() const = 0;
  // Copies `other` (a history of the same element) into this one without allocating.
  virtual void assign(const History& other) = 0;
  // Flattens into numbers for checkpoints; load() restores exactly what save() wrote.
  virtual void save(std::vector<double>* out) const = 0;
  virtual void load(std::span<const double> in) = 0;
};

class Element {
 public:
  virtual ~Element() = default;

  // Global rows (into the LinearModel) this element reads and loads, in the order
  // of the local vectors q, v, force and of the Jacobians' rows and columns.
  virtual std::span<const Index> dofs() const = 0;
  virtual Traits traits() const = 0;
  // nullptr for a history-free element.
  virtual std::unique_ptr<History> initial_history() const { return nullptr; }

  // Force on dofs() at step.to, given local q, v at step.to and the history
  // committed at step.from.
  // Arguments:
  //   q, v       local displacement and velocity, size dofs().size()
  //   committed  history at step.from; null for a history-free element
  //   force      output, size dofs().size(); always written
  //   dfdq, dfdv outputs (n x n, pre-sized by the caller) or null: not wanted
  //   trial      output history at step.to, or null: not wanted
  // Return value: ok, retry (shorten the step), fatal.
  // Notes: does not allocate; writes every requested output.
  virtual Status evaluate(const Step& step, ConstVec q, ConstVec v, const History* committed,
                          Vec force, Mat* dfdq, Mat* dfdv, History* trial) const = 0;

  // Linear elements (traits().linear) add their damping C(omega) and stiffness
  // K(omega) as global triplets (f = -C v - K q), so that solvers fold them into
  // their matrices. Either pointer may be null. Returns false for a non-linear element.
  virtual bool linear_matrices(double omega, std::vector<Triplet>* damping,
                               std::vector<Triplet>* stiffness) const {
    (void)omega, (void)damping, (void)stiffness;
    return false;
  }

  // Diagnostics that writers can record (contact force per blade, incursion, ...):
  // names of the channels ("blade3.force"), and their values for the given state
  // (arguments as for evaluate; values has probe_names().size() entries).
  virtual std::vector<std::string> probe_names() const { return {}; }
  virtual void probe(const Step& step, ConstVec q, ConstVec v, const History* committed,
                     Vec values) const {
    (void)step, (void)q, (void)v, (void)committed, (void)values;
  }

  // A short description for messages: "element 3 (annular_snub)".
  virtual std::string describe() const { return "element"; }
};

}  // namespace rub
