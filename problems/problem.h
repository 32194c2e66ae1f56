// A problem (a scene): the course's state vector s, its dotFinder f(t, s) -> sdot, and,
// for mechanical scenes, the applyAllForces split into positions q, velocities v and
// accelerations a(t, q, v), with s = [q; v]. A problem knows physics and nothing about
// solvers (docs/architecture.md, "The course's vocabulary, kept in the code").
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <complex>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "support/parameters.h"

namespace solverlab {

// Filled by reference only (add_acceleration_jacobian): the few files that fill or factor one
// include support/band_matrix.h, not every file that includes this one.
class BandMatrix;

using State = Eigen::VectorXd;
using ConstVector = Eigen::Ref<const Eigen::VectorXd>;
using Vector = Eigen::Ref<Eigen::VectorXd>;

// A boundary the state may cross inside a step (a wall, the floor). `distance` is
// positive inside the allowed region; the simulation loop locates a sign change by
// bisection of the step when the problem asks for event contacts.
struct ContactEvent {
  std::string kind;  // "floor", "wall"
  double t;
  State after;  // the state just after the bounce
};

// A point of the plane the positions' (x, y) pairs live in.
struct PlanePoint {
  double x = 0, y = 0;
};

// A fixed straight boundary of that plane: the points p with (p - point) . normal = 0, the
// allowed side the one `normal` points into.
struct ContactPlane {
  std::string kind;  // as in ContactEvent: "floor", "wall"
  PlanePoint point, normal;
};

// What a mechanical scene's forces depend on, beyond positions: a solver's geometric
// properties (symplectic, time-reversible) and some orders hold only for some of these
// (SolverProperties, solvers/solver.h: holds_for). A scene that is both velocity- and
// time-dependent counts as velocity-dependent, the stricter of the two.
enum class ForceType { position_only, velocity_dependent, time_dependent };
class Problem;
ForceType force_type(const Problem& problem);
const char* force_type_name(ForceType type);  // "position-only", "velocity-dependent", "time-dependent"

class Problem {
 public:
  explicit Problem(Parameters parameters) : parameters_(std::move(parameters)) {}
  virtual ~Problem() = default;

  virtual std::string name() const = 0;
  virtual std::vector<std::string> component_names() const = 0;
  virtual int dim() const = 0;
  virtual State initial_state() const = 0;

  // dotFinder: sdot = f(t, s). Must not allocate.
  virtual void f(double t, const State& s, State& sdot) const = 0;

  // Mechanical scenes: s = [q; v] with q and v of length position_count().
  // 0 means the problem is not mechanical (Verlet-type solvers refuse it).
  virtual int position_count() const { return 0; }
  virtual void acceleration(double t, ConstVector q, ConstVector v, Vector a) const;
  virtual bool forces_depend_on_velocity() const { return false; }
  // An external, time-dependent force (forced-oscillator): f depends on t, so the energy
  // is not conserved and a solver must pass every stage its own time.
  virtual bool forces_depend_on_time() const { return false; }
  // Where the scene is tied to the ground: the fixed point its first body hangs from by a rod
  // or a spring (a pendulum's pivot, a rope's pinned end), in the coordinates of the positions'
  // (x, y) pairs. It is not in the state; its force on the first body is in a(t, q, v). None:
  // nothing holds the bodies in place.
  virtual std::optional<PlanePoint> anchor() const { return std::nullopt; }
  // The fixed boundaries the bodies bounce off (do_constraints, boundary_distance): each a
  // line of the positions' plane. Empty: no contacts.
  virtual std::vector<ContactPlane> contact_planes() const { return {}; }

  // Energy (the CSV column) and further invariants, by name.
  virtual bool has_energy() const { return false; }
  virtual double energy(const State& s) const;
  // The scale that relative energy errors are divided by; |E0| unless E0 can be 0.
  virtual double energy_scale(const State& s0) const;
  virtual std::vector<std::string> invariant_names() const { return {}; }
  virtual double invariant(int index, const State& s) const;

  // Exact solution, where one exists.
  virtual bool has_exact() const { return false; }
  virtual void exact(double t, State& s) const;

  // States published for the scene (a test set's reference solution, a periodic orbit's
  // return to its start), each with its source: at those times they are the truth, with
  // error bar 0 (experiments/metrics/truth.h). None where the parameters differ from the
  // published problem's.
  struct PublishedState {
    double t;
    State state;
    std::string source;
  };
  virtual std::vector<PublishedState> published_states() const { return {}; }

  // Analytic Jacobian df/ds. Problems without one get a finite-difference Jacobian
  // from the System wrapper. Sparse problems say so and fill the sparse form.
  virtual bool has_jacobian() const { return false; }
  virtual void jacobian(double t, const State& s, Eigen::MatrixXd& J) const;
  virtual bool jacobian_is_sparse() const { return false; }
  virtual void sparse_jacobian(double t, const State& s, Eigen::SparseMatrix<double>& J) const;
  // A mechanical scene's acceleration Jacobian in band form, for the implicit solvers'
  // velocity-reduced Newton (solvers/newton.h): the half-bandwidth w of da/dq and da/dv
  // (zero wherever |i - j| > w), -1 when the problem gives none; and cq da/dq + cv da/dv at
  // s = [q; v], added into `band` (position_count() square). Must not allocate.
  virtual int acceleration_jacobian_bandwidth() const { return -1; }
  virtual void add_acceleration_jacobian(double t, const State& s, double cq, double cv, BandMatrix& band) const;

  // doConstraints: repair s2 after a step (bounces). Returns true when it changed the
  // state, so that solvers with history restart. Appends what it did to `events`.
  virtual bool has_constraints() const { return false; }
  virtual bool do_constraints(double t, State& s, std::vector<ContactEvent>* events) const;
  // With event contacts the loop locates the crossing inside the step; the smallest
  // signed distance to a boundary the state is moving into (> 0: inside).
  virtual bool event_contacts() const { return false; }
  virtual double boundary_distance(const State& s) const;

  // Highest natural frequency (rad per time unit), NaN when unknown.
  virtual double highest_frequency() const;
  // The natural period, where the motion has one (`--periods N` runs N of them), with what
  // it is ("2 pi/omega"); none for a scene without one.
  struct Period {
    double value;
    std::string formula;
  };
  virtual std::optional<Period> period() const { return std::nullopt; }
  // A linear test scene s' = A s whose stability is that of y' = lambda y along lambda's ray
  // (dahlquist: lambda; the oscillator: i omega): the stability experiment compares its
  // measured limits with the methods' stability functions there. None for other scenes.
  virtual std::optional<std::complex<double>> test_eigenvalue() const { return std::nullopt; }
  // The unit t is measured in, a fact of the equations as written: "s" for a scene in SI
  // units (metres, kilograms, seconds), "time units" for a dimensionless one (Kepler's orbit in
  // units where G M = 1). A time scale proper is period() and highest_frequency().
  virtual std::string time_unit() const { return "time units"; }
  // Free text for `describe`: units, layout, what makes the scene interesting.
  virtual std::string notes() const { return ""; }

  const Parameters& parameters() const { return parameters_; }

 protected:
  Parameters parameters_;
};

struct ProblemEntry {
  std::string name;
  std::string summary;
  std::function<Parameters()> parameters;  // defaults and ranges
  std::function<std::unique_ptr<Problem>(const Parameters&)> make;
};

}  // namespace solverlab
