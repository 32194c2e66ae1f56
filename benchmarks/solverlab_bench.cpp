// solverlab_bench: what a step costs, for the hand-written solvers and their
// Boost.Odeint and GSL counterparts, read against the cost of f and the memory bandwidth
// of the machine. Google Benchmark; run with scripts/bench.sh (docs/performance.md).
//
// Every benchmark is named  kind/solver/library/problem/n  (fields unused by a kind are
// "-") so that reports/performance.cpp can parse the CSV. A step's solver is the
// hand-written solver it is paired with (a library stepper's row names its pair), and a
// library stepper that is not itself a registered solver adds its own name to the library,
// library:stepper (step/midpoint/gsl:rk2/...): the report reads the pairs from the names.
//   step/...     one step, repeated from the same s1 (the steady-state cost, no drift to
//                blow-up on an unstable h); counter f_per_step = counted f (or
//                acceleration) evaluations per step, from System. One warm-up step before
//                timing starts (ab2's start, velocity-verlet's first a1, GSL's allocation).
//   f/-/-/...    one System::f: the unit of overhead = ns_per_step / (f_per_step * f_ns).
//   triad/...    STREAM triad a = b + q c on three state-sized arrays, 24 bytes per element
//                counted (no write-allocate), reported as bytes_per_second.
//   inverse-mass/{mass,inverse}/-/rope-chain/n   (n = 10 ... 10^6, every decade) rope-chain's f written dividing by the
//                mass against multiplying by the stored inverse mass (the claims issue),
//                two implementations in this file on the same data, checked against the
//                problem's own f before timing.
// Fair pairs: all three libraries step the same Eigen::VectorXd state through the same
// System (the same virtual Problem::f and counter). odeint uses vector_space_algebra on
// VectorXd (solvers/references/odeint_adapter.h). GSL works on double*: the adapter
// (GslFixed, and GslStep below, identical) copies s1 into s2 and GSL steps s2.data() in
// place; each GSL f call copies y into a VectorXd and the result back out
// (GslSystem::function: two state copies per f, since System::f takes a VectorXd).
// Pairs: euler ~ odeint euler; midpoint ~ GSL rk2 (embedded 2(3), more f per step: compare
// per f-evaluation); rk4 ~ odeint runge_kutta4 and GSL rk4 (step doubling, 11 f per step:
// compare per f-evaluation); ab2 ~ odeint adams_bashforth<2>; velocity-verlet ~ odeint
// velocity_verlet; implicit-euler ~ odeint rosenbrock4 (fixed step: implicit_euler is
// unusable) and GSL rk1imp. Implicit pairs run on kepler and rope-chain n = 10, 100 only:
// the libraries' Jacobians and LU are dense (n = 1000 is a 4000 x 4000 LU per step, tens of
// seconds); implicit-euler alone (sparse LU) also runs at n = 1000, 10000.
// Stiff steps at scale (docs/performance.md, "Stiff steps at scale"): step/implicit-euler, step/implicit-midpoint (fixed h, as
// above) and step/cvode-bdf (banded LU) on rope-chain n = 10^3, 10^4, 10^5. CVODE chooses
// its own h and order, so step/cvode-bdf is its average step: each iteration is one
// CV_ONE_STEP call continuing the same integration (rtol = atol = 1e-6, after 20 warm-up
// steps), with its Jacobians and factorisations (every <= 20 steps) spread over the
// steps; f_per_step counts CVODE's f and, through System, nothing is missed.
#include <benchmark/benchmark.h>

#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "benchmarks/rosenbrock4_step.h"
#include "problems/registry.h"
#include "solvers/references/cvode.h"
#include "solvers/references/gsl_adapter.h"
#include "solvers/registry.h"

namespace solverlab::bench {
namespace {

struct Scene {
  std::string problem;
  long n;  // rope-chain masses; 1 for kepler
  std::unique_ptr<Problem> make() const {
    if (problem == "kepler") return make_problem("kepler", {});
    return make_problem("rope-chain", {"masses=" + std::to_string(n)});
  }
  // A step well inside every explicit solver's stability region.
  double h(const Problem& p) const { return problem == "kepler" ? 1e-3 : 0.1 / p.highest_frequency(); }
  // Off the straight rest line so that every spring is stretched and bent.
  State start(const Problem& p) const {
    State s = p.initial_state();
    for (Eigen::Index i = 0; i < s.size(); ++i) s[i] += 1e-3 * std::sin(double(i));
    return s;
  }
};

const std::vector<long> kRopeSizes = {10, 1000, 100000, 1000000};
// The inverse-mass-faster claim decides from at least six pairs (experiments/claims/inverse_mass_faster.cpp): every decade.
const std::vector<long> kInverseMassSizes = {10, 100, 1000, 10000, 100000, 1000000};

std::string name(const std::string& kind, const std::string& solver, const std::string& library,
                 const Scene& sc) {
  return kind + "/" + solver + "/" + library + "/" + sc.problem + "/" + std::to_string(sc.n);
}

// The minimum time per repetition: enough iterations at small n, one or two at n = 1e6.
double min_time(const Scene& sc) { return sc.n >= 100000 ? 0.2 : 0.05; }

// GSL's rk2 and rk1imp are not registered solvers: this is GslFixed
// (solvers/references/gsl_fixed_step.cpp) for them, through the same GslSystem.
class GslStep {
 public:
  GslStep(System& sys, const gsl_odeiv2_step_type* type, double h)
      : gsys_(sys, true),
        driver_(gsl_odeiv2_driver_alloc_y_new(gsys_.get(), type, h, 1e-12, 1e-12)),
        yerr_(sys.dim()) {}
  void step(double t, const State& s1, double h, State& s2) {
    s2 = s1;
    const int status =
        gsl_odeiv2_step_apply(driver_->s, t, h, s2.data(), yerr_.data(), nullptr, nullptr, gsys_.get());
    if (status != GSL_SUCCESS) failed_ = true;
  }
  bool failed() const { return failed_; }

 private:
  GslSystem gsys_;
  GslDriver driver_;
  State yerr_;
  bool failed_ = false;
};

// Times step() from the same s1; a warm-up step first.
// Google Benchmark's CSV needs the same counters in every run: dim and f_per_step are set
// by every benchmark, first thing (f_per_step is 1 for f, 0 for the triad).
void set_counters(benchmark::State& st, double dim, double f_per_step) {
  st.counters["dim"] = dim;
  st.counters["f_per_step"] = f_per_step;
}

void time_steps(benchmark::State& st, System& sys, const std::function<bool()>& step) {
  set_counters(st, sys.dim(), 0);
  if (!step()) {
    st.SkipWithError("step failed");
    return;
  }
  const long f0 = sys.f_evals();
  for (auto _ : st) {
    if (!step()) {
      st.SkipWithError("step failed");
      break;
    }
    benchmark::ClobberMemory();
  }
  set_counters(st, sys.dim(), double(sys.f_evals() - f0) / double(st.iterations()));
}

void register_solver(const std::string& solver, const std::string& library, const std::string& spec,
                     const Scene& sc) {
  benchmark::RegisterBenchmark(name("step", solver, library, sc).c_str(),
                               [=](benchmark::State& st) {
                                 auto p = sc.make();
                                 System sys(*p);
                                 auto solver_ptr = make_solver(spec);
                                 const State s1 = sc.start(*p);
                                 State s2(s1.size());
                                 const double h = sc.h(*p);
                                 solver_ptr->reset(sys, 0, s1, h);
                                 time_steps(st, sys, [&] {
                                   const bool ok = solver_ptr->step(sys, 0, s1, h, s2).ok;
                                   benchmark::DoNotOptimize(s2.data());
                                   return ok;
                                 });
                               })
      ->Unit(benchmark::kMicrosecond)
      ->MinTime(min_time(sc));
}

void register_gsl(const std::string& pair, const std::string& stepper, const gsl_odeiv2_step_type* type,
                  const Scene& sc) {
  benchmark::RegisterBenchmark(name("step", pair, "gsl:" + stepper, sc).c_str(),
                               [=](benchmark::State& st) {
                                 auto p = sc.make();
                                 System sys(*p);
                                 const State s1 = sc.start(*p);
                                 State s2(s1.size());
                                 const double h = sc.h(*p);
                                 GslStep g(sys, type, h);
                                 time_steps(st, sys, [&] {
                                   g.step(0, s1, h, s2);
                                   benchmark::DoNotOptimize(s2.data());
                                   return !g.failed();
                                 });
                               })
      ->Unit(benchmark::kMicrosecond)
      ->MinTime(min_time(sc));
}

void register_rosenbrock4(const Scene& sc) {
  benchmark::RegisterBenchmark(name("step", "implicit-euler", "odeint:rosenbrock4", sc).c_str(),
                               [=](benchmark::State& st) {
                                 auto p = sc.make();
                                 System sys(*p);
                                 const State s1 = sc.start(*p);
                                 State s2(s1.size());
                                 const double h = sc.h(*p);
                                 Rosenbrock4Step r(sys);
                                 time_steps(st, sys, [&] {
                                   r.step(0, s1, h, s2);
                                   benchmark::DoNotOptimize(s2.data());
                                   return s2.allFinite();
                                 });
                               })
      ->Unit(benchmark::kMicrosecond)
      ->MinTime(min_time(sc));
}

// CVODE's average step: one CV_ONE_STEP per iteration (see the header comment).
void register_cvode_bdf(const Scene& sc) {
  benchmark::RegisterBenchmark(name("step", "cvode-bdf", "sundials", sc).c_str(),
                               [=](benchmark::State& st) {
                                 auto p = sc.make();
                                 System sys(*p);
                                 auto solver = make_solver("cvode-bdf:rtol=1e-6,atol=1e-6");
                                 auto& cvode = static_cast<CvodeSolver&>(*solver);
                                 State s = sc.start(*p);
                                 double t = 0;
                                 long accepted = 0, rejected = 0;
                                 cvode.begin(sys);
                                 cvode.restart(t, s);
                                 bool ok = true;
                                 for (int i = 0; i < 20 && ok; ++i)
                                   ok = cvode.advance(1e9, true, t, s, accepted, rejected).empty();
                                 accepted = 0;
                                 time_steps(st, sys, [&] {
                                   ok = ok && cvode.advance(1e9, true, t, s, accepted, rejected).empty();
                                   benchmark::DoNotOptimize(s.data());
                                   return ok;
                                 });
                               })
      ->Unit(benchmark::kMicrosecond)
      ->MinTime(min_time(sc));
}

void register_f(const Scene& sc) {
  benchmark::RegisterBenchmark(name("f", "-", "-", sc).c_str(),
                               [=](benchmark::State& st) {
                                 auto p = sc.make();
                                 System sys(*p);
                                 const State s = sc.start(*p);
                                 State sdot(s.size());
                                 for (auto _ : st) {
                                   sys.f(0, s, sdot);
                                   benchmark::DoNotOptimize(sdot.data());
                                   benchmark::ClobberMemory();
                                 }
                                 set_counters(st, sys.dim(), 1);
                               })
      ->Unit(benchmark::kMicrosecond)
      ->MinTime(min_time(sc));
}

void register_triad(const Scene& sc) {
  benchmark::RegisterBenchmark(name("triad", "-", "-", sc).c_str(),
                               [=](benchmark::State& st) {
                                 const Eigen::Index dim = sc.problem == "kepler" ? 4 : 4 * sc.n;
                                 State a = State::Zero(dim), b = State::Constant(dim, 1.0),
                                       c = State::Constant(dim, 2.0);
                                 double q = 0.5;
                                 for (auto _ : st) {
                                   benchmark::DoNotOptimize(q);
                                   a.noalias() = b + q * c;
                                   benchmark::DoNotOptimize(a.data());
                                   benchmark::ClobberMemory();
                                 }
                                 st.SetBytesProcessed(st.iterations() * 24 * dim);
                                 set_counters(st, double(dim), 0);
                               })
      ->Unit(benchmark::kMicrosecond)
      ->MinTime(min_time(sc));
}

// rope-chain's acceleration (problems/rope_chain.cpp, defaults L = M = 1, K = 100, C = 0,
// g = 9.81, free end) with the mass division written two ways.
template <bool kStoredInverse>
void rope_f(int n, double l0, double m, double inv_m, double k, double g, const State& s,
            State& sdot) {
  const Eigen::Index p = 2 * n;
  sdot.head(p) = s.tail(p);
  const double* q = s.data();
  double* a = sdot.data() + p;
  for (int i = 0; i < n; ++i) a[2 * i] = 0, a[2 * i + 1] = -g;
  for (int j = 0; j < n; ++j) {
    double dx = q[2 * j], dy = q[2 * j + 1];
    if (j > 0) dx -= q[2 * j - 2], dy -= q[2 * j - 1];
    const double d = std::sqrt(dx * dx + dy * dy), ux = dx / d, uy = dy / d;
    const double tension = k * (d - l0);
    double fx, fy;
    if constexpr (kStoredInverse) {
      fx = tension * ux * inv_m, fy = tension * uy * inv_m;
    } else {
      fx = tension * ux / m, fy = tension * uy / m;
    }
    a[2 * j] -= fx, a[2 * j + 1] -= fy;
    if (j > 0) a[2 * j - 2] += fx, a[2 * j - 1] += fy;
  }
}

template <bool kStoredInverse>
void register_inverse_mass(long n) {
  const Scene sc{"rope-chain", n};
  benchmark::RegisterBenchmark(
      name("inverse-mass", kStoredInverse ? "inverse" : "mass", "-", sc).c_str(),
      [=](benchmark::State& st) {
        auto p = sc.make();
        const State s = sc.start(*p);
        State sdot(s.size()), reference(s.size());
        set_counters(st, double(s.size()), 1);
        const double m = 1.0 / double(n), inv_m = 1 / m;
        p->f(0, s, reference);
        rope_f<kStoredInverse>(int(n), 1.0 / double(n), m, inv_m, 100.0 * double(n), 9.81, s, sdot);
        if (!((sdot - reference).lpNorm<Eigen::Infinity>() <= 1e-9 * reference.lpNorm<Eigen::Infinity>())) {
          st.SkipWithError("differs from rope-chain's f");
          return;
        }
        for (auto _ : st) {
          rope_f<kStoredInverse>(int(n), 1.0 / double(n), m, inv_m, 100.0 * double(n), 9.81, s, sdot);
          benchmark::DoNotOptimize(sdot.data());
          benchmark::ClobberMemory();
        }
      })
      ->Unit(benchmark::kMicrosecond)
      ->MinTime(min_time(sc));
}

void register_all() {
  std::vector<Scene> scenes = {{"kepler", 1}};
  for (long n : kRopeSizes) scenes.push_back({"rope-chain", n});
  for (const Scene& sc : scenes) {
    register_triad(sc);
    register_f(sc);
    register_solver("euler", "hand-written", "euler", sc);
    register_solver("euler", "odeint", "odeint-euler", sc);
    register_solver("midpoint", "hand-written", "midpoint", sc);
    register_gsl("midpoint", "rk2", gsl_odeiv2_step_rk2, sc);
    register_solver("rk4", "hand-written", "rk4", sc);
    register_solver("rk4", "odeint", "odeint-rk4", sc);
    register_solver("rk4", "gsl", "gsl-rk4", sc);
    register_solver("ab2", "hand-written", "ab2", sc);
    register_solver("ab2", "odeint", "odeint-ab2", sc);
    register_solver("velocity-verlet", "hand-written", "velocity-verlet", sc);
    register_solver("velocity-verlet", "odeint", "odeint-velocity-verlet", sc);
  }
  std::vector<Scene> implicit = {{"kepler", 1}, {"rope-chain", 10}, {"rope-chain", 100}};
  for (const Scene& sc : implicit) {
    if (sc.n == 100) register_f(sc), register_triad(sc);  // not in the explicit sizes
    register_solver("implicit-euler", "hand-written", "implicit-euler", sc);
    register_rosenbrock4(sc);
    register_gsl("implicit-euler", "rk1imp", gsl_odeiv2_step_rk1imp, sc);
  }
  for (long n : {1000L, 10000L, 100000L}) {
    const Scene sc{"rope-chain", n};
    if (n == 10000) register_f(sc), register_triad(sc);
    register_solver("implicit-euler", "hand-written", "implicit-euler", sc);
    register_solver("implicit-midpoint", "hand-written", "implicit-midpoint", sc);
    register_cvode_bdf(sc);
  }
  for (long n : kInverseMassSizes) register_inverse_mass<false>(n), register_inverse_mass<true>(n);
}

}  // namespace
}  // namespace solverlab::bench

int main(int argc, char** argv) {
  solverlab::bench::register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
