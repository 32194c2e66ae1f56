// `solverlab run`: one solver on one problem, the trajectory as CSV with header
// t,<state component names>[,energy], a row every N steps plus t=0 and the last step.
// Adaptive references take --tol TOL (rtol = atol = TOL) in place of --dt; --dt then only
// sets the output interval (rows at each multiple of it, by dense output or by stepping
// to each output time; without it, a row per accepted step). The last row is the state at T.
// Progress (a terminal, after 2 s): steps done of the total, or for an adaptive solver,
// whose step count is not known ahead, the simulated time in thousandths of T; none
// while the CSV itself goes to the terminal.
#include <unistd.h>

#include <cmath>
#include <iostream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/horizon.h"
#include "support/csv.h"
#include "support/output_file.h"
#include "experiments/simulation.h"
#include "problems/registry.h"
#include "solvers/registry.h"
#include "support/errors.h"
#include "support/format.h"

namespace solverlab {

void define_run(CLI::App& c) {
  add_problem(c);
  add_required(c, "--solver", "SPEC", "a solver, NAME[:option=value,...] (`solverlab list`)");
  add_option(c, "--dt", "H", "the step of a fixed-step solver; for an adaptive one, the output interval");
  add_option(c, "--tol", "TOL", "an adaptive solver's tolerance (rtol = atol = TOL)");
  add_t_end(c);
  add_settings(c);
  add_option(c, "--every", "N", "write a row every N steps (and t=0 and the last step)", "1");
  add_output(c, "the trajectory CSV");
  add_option(c, "--contacts", "FILE", "the contact events (t,kind,x,y,vx,vy), for a scene with constraints");
  add_choice(c, "--last-step", {"exact", "shorten"},
             "exact: T must be a whole number of steps; shorten: the last step ends at T");
  add_max_steps(c);
  add_quiet(c);
  add_examples(c, {"solverlab run kepler --solver rk4 --dt 0.01 --t-end 6.28 --out kepler.csv",
                   "solverlab run harmonic --solver odeint-dopri5 --tol 1e-8 --dt 0.1 --periods 2",
                   "solverlab run bouncing-ball --solver velocity-verlet --dt 0.01 --t-end 3 --contacts bounces.csv"});
}

int command_run(const Arguments& a) {
  auto problem = make_problem(a.required("PROBLEM"), a.all("set"));
  const std::string spec = a.required("solver");
  auto solver = make_solver(spec);
  const bool adaptive = solver->is_adaptive();
  if (auto tol = a.optional_number("tol")) {
    if (!adaptive)
      throw UsageError("run: --tol is for the adaptive references (odeint-dopri5, odeint-rkf78, "
                       "gsl-rk8pd, ...); " + solver->name() + " is fixed-step: give --dt H, not --tol");
    if (!(*tol > 0) || !std::isfinite(*tol))
      throw UsageError("run: --tol must be a finite number > 0, got " + format_number(*tol));
    const std::string t = format_number(*tol);
    solver = make_solver(spec + (spec.find(':') == std::string::npos ? ":" : ",") + "rtol=" + t +
                         ",atol=" + t);
  }
  check_fits(*solver, *problem);

  RunOptions options;
  if (!adaptive && !a.has("dt"))
    throw UsageError("run: " + solver->name() + " is fixed-step: give --dt H (the step); "
                     "--tol is only for the adaptive references");
  const Horizon h = horizon(a);
  options.dt = a.has("dt") ? whole_step(h, a.number("dt"), "run") : 0;
  options.t_end = h.t_end;
  options.max_steps = a.integer("max-steps", options.max_steps, 1);
  options.shorten_last_step = a.choice("last-step", {"exact", "shorten"}) == "shorten";
  options.last_step_option = true;
  if (adaptive && options.dt != 0) {  // the output interval: checked like a step
    RunOptions interval = options;
    interval.shorten_last_step = true;
    step_count(interval);
  }
  const long n = adaptive ? -1 : step_count(options);
  const long every = a.integer("every", 1, 1);
  const auto contacts_path = a.value("contacts");
  if (contacts_path && !problem->has_constraints())
    throw UsageError("run: --contacts needs a problem with constraints; " + problem->name() +
                     " has none");

  std::vector<std::string> names = {"--out"}, paths = {a.value("out").value_or("-")};
  if (contacts_path) names.push_back("--contacts"), paths.push_back(*contacts_path);
  check_outputs("run", names, paths, a.has("force"));
  OutputFile out(a.value("out").value_or("-"));
  std::optional<OutputFile> contacts;
  if (contacts_path) contacts.emplace(*contacts_path);

  std::ostream& csv = out.stream();
  csv.precision(17);
  csv << "t";
  for (const auto& c : problem->component_names()) csv << "," << c;
  if (problem->has_energy()) csv << ",energy";
  csv << "\n";
  auto write_row = [&](double t, const State& s) {
    csv << format_number(t);  // csv_number: a non-finite value is written NA, never nan
    for (double x : s) csv << "," << csv_number(x);
    if (problem->has_energy()) csv << "," << csv_number(problem->energy(s));
    csv << "\n";
  };
  double last_written = -1;  // the time of the last row
  // Not while the rows themselves stream to the terminal: they would break the line.
  const bool rows_on_terminal = a.value("out").value_or("-") == "-" && ::isatty(1) == 1;
  ProgressLine progress = command_progress(a, "run", !rows_on_terminal);
  const long total = adaptive ? 1000 : n;
  long calls = 0;
  RunResult result = simulate(*problem, *solver, options, [&](long i, double t, const State& s) {
    if (i % every == 0 || i == n || (adaptive && t >= options.t_end)) {
      write_row(t, s);
      last_written = t;
    }
    // Every 256th call: a clock read each step would slow the cheapest steps measurably.
    if (progress.live() && ++calls % 256 == 0)
      progress.update(adaptive ? long(1000 * t / options.t_end) : i, total,
                      "t=" + format_significant(t, 4) + " of " + format_significant(options.t_end, 4));
  });
  progress.update(adaptive ? long(1000 * result.t_final / options.t_end) : result.steps, total);
  progress.finish();
  if (result.failed && last_written != result.t_final) write_row(result.t_final, result.final_state);
  out.commit();

  if (contacts) {
    std::ostream& c = contacts->stream();
    c << "t,kind,x,y,vx,vy\n";
    for (const auto& e : result.contacts) {
      c << format_number(e.t) << "," << e.kind;
      for (int k = 0; k < 4; ++k) c << "," << format_number(e.after[k]);
      c << "\n";
    }
    contacts->commit();
  }
  if (result.failed) {
    std::cerr << "solverlab: run stopped at t=" << format_significant(result.failure_time, 4) << ": "
              << result.failure << " (the CSV ends at the last finite state, t="
              << format_significant(result.t_final, 4) << ")\n";
    return exit_numerical_failure;
  }
  return 0;
}

}  // namespace solverlab
