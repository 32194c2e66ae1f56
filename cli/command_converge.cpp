// `solverlab converge PROBLEM --solver SPEC [--dts LIST | --dt-range LO:HI:N | --tols LIST |
//  --tol-range LO:HI:N] --t-end T [--set k=v]... [--format text|json] [--out FILE] [--force]`:
// global error at T and f-evaluations per dt (or per tolerance, for an adaptive solver)
// and the fitted order (experiments/metrics/convergence.h says how the window and the
// round-off floor are found). Progress (a terminal, after 2 s): steps done of all the
// runs' steps, or runs done of the tolerances.
#include <cmath>
#include <sstream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/horizon.h"
#include "experiments/metrics/convergence.h"
#include "support/errors.h"
#include "support/format.h"
#include "support/output_file.h"

namespace solverlab {

static std::string convergence_text(const Convergence& c, const ConvergenceRequest& rq);

void define_converge(CLI::App& c) {
  add_problem(c);
  add_required(c, "--solver", "SPEC", "a solver, NAME[:option=value,...] (`solverlab list`)");
  add_option(c, "--dts", "H1,H2,...", "the steps (fixed-step solvers), a comma-separated list");
  add_option(c, "--dt-range", "LO:HI:N", "N steps from LO to HI, evenly spaced in log dt");
  add_option(c, "--tols", "T1,T2,...", "the tolerances (adaptive solvers: rtol = atol), a comma-separated list");
  add_option(c, "--tol-range", "LO:HI:N", "N tolerances from LO to HI, evenly spaced in log tol");
  add_t_end(c);
  add_settings(c);
  add_choice(c, "--format", {"text", "json"}, "how the result is written");
  add_output(c, "the result");
  add_max_steps(c);
  add_quiet(c);
  add_examples(c, {"solverlab converge harmonic --solver rk4 --dts 0.1,0.05,0.025 --t-end 10",
                   "solverlab converge kepler --solver velocity-verlet --dt-range 1e-3:1e-1:8 --periods 1",
                   "solverlab converge spring-pendulum --solver odeint-dopri5 --tol-range 1e-10:1e-4:7 --t-end 5",
                   "solverlab converge spring-pendulum --solver midpoint --dt-range 1e-3:1e-2:5 --t-end 5 --format json --out c.json"});
}

namespace {

// The values of one sweep option, checked in its own name before the request's checks
// (which speak of a single --dt or --tol): each positive and finite, a step no longer than
// the horizon, a tolerance at most 1, none twice.
void check_sweep(const Arguments& a, const std::string& option, const std::vector<double>& values, double t_end) {
  const std::string given = "converge: --" + option + "='" + *a.value(option) + "'";
  const bool steps = option.rfind("dt", 0) == 0;
  for (size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (!(v > 0) || !std::isfinite(v))
      throw UsageError(given + ": " + format_number(v) + " must be a positive finite number");
    if (steps && v > t_end)
      throw UsageError(given + ": dt=" + format_number(v) + " is longer than --t-end=" + format_number(t_end) +
                       "; each dt must be <= t_end");
    if (!steps && v > 1) throw UsageError(given + ": tol=" + format_number(v) + " must be in (0, 1]");
    for (size_t j = 0; j < i; ++j)
      if (values[j] == v) throw UsageError(given + " gives " + format_number(v) + " twice; give each value once");
  }
}

}  // namespace

int command_converge(const Arguments& a) {
  const std::string format = a.choice("format", {"text", "json"});
  ConvergenceRequest rq;
  rq.problem = a.required("PROBLEM");
  rq.settings = a.all("set");
  rq.solver = a.required("solver");
  rq.t_end = horizon(a).t_end;  // each dt is then rounded to a whole number of steps of T
  rq.max_steps = a.integer("max-steps", rq.max_steps, 1);
  const int sweeps = int(a.has("dts")) + a.has("dt-range") + a.has("tols") + a.has("tol-range");
  if (sweeps != 1) throw UsageError("converge: give one of --dts, --dt-range (fixed-step), --tols, --tol-range (adaptive)");
  if (a.has("dts")) rq.dts = parse_number_list(*a.value("dts"), "dts");
  if (a.has("dt-range")) rq.dts = parse_dt_range(*a.value("dt-range"));
  if (a.has("tols")) rq.tols = parse_number_list(*a.value("tols"), "tols");
  if (a.has("tol-range")) {
    // Log-spaced tolerances as a person would write them: 1e-05, not 1.0000000000000006e-05.
    for (double tol : parse_dt_range(*a.value("tol-range"), "tol-range"))
      rq.tols.push_back(std::stod(format_significant(tol, 10)));
  }
  for (const std::string option : {"dts", "dt-range"})
    if (a.has(option)) check_sweep(a, option, rq.dts, rq.t_end);
  for (const std::string option : {"tols", "tol-range"})
    if (a.has(option)) check_sweep(a, option, rq.tols, rq.t_end);
  validate(rq);
  const std::string path = a.value("out").value_or("-");
  check_outputs("converge", {"--out"}, {path}, a.has("force"));
  ProgressLine progress = command_progress(a, "converge");
  const Convergence c = converge(rq, progress.report());
  progress.finish();
  OutputFile out(path);
  out.stream() << (format == "json" ? convergence_json(c) + "\n" : convergence_text(c, rq));
  out.commit();
  return 0;
}

// For a person: 4 significant digits (the CSV and JSON formats keep every digit).
static std::string shown(double x) { return format_significant(x, 4); }

static std::string convergence_text(const Convergence& c, const ConvergenceRequest& rq) {
  std::ostringstream out;
  const bool adaptive = !c.tols.empty();
  out << c.solver << " on " << rq.problem << " at T=" << shown(rq.t_end)
            << " (truth: " << c.truth << ", error bar " << shown(c.reference_error_bar)
            << (c.truth_sufficient ? "" : ", INSUFFICIENT") << ")\n";
  for (size_t i = 0; i < c.dts.size(); ++i)
    out << (adaptive ? "  tol=" + shown(c.tols[i]) + "  mean dt=" : "  dt=") << shown(c.dts[i])
        << "  error=" << shown(c.errors[i]) << "  f-evals=" << c.f_evals[i]
        << (c.failures[i].empty() ? "" : "  failed: " + c.failures[i]) << "\n";
  out << "order " << (c.order ? format_order(*c.order) : "n/a (fewer than 2 points in the window)")
            << " (declared " << (c.order_condition.empty() ? std::to_string(c.declared_order) : c.order_condition) << ")";
  if (c.window_dt_max)
    out << (adaptive ? " over mean dt in [" : " over dt in [") << shown(*c.window_dt_min) << ", "
              << shown(*c.window_dt_max) << "]";
  out << "\n";
  if (c.tolerance_slope)
    out << "error against tolerance: slope " << shown(*c.tolerance_slope) << " (1: proportional)\n";
  if (c.roundoff_dt)
    out << (adaptive ? "round-off from mean dt=" : "round-off from dt=") << shown(*c.roundoff_dt)
              << " down (floor " << shown(*c.roundoff_floor) << ")\n";
  return out.str();
}

}  // namespace solverlab
