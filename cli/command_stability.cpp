// `solverlab stability PROBLEM --solver SPEC [--steps N] [--set k=v]... [--format text|json]
//  [--out FILE] [--force]`:
// the largest stable dt under the documented criterion (experiments/metrics/stability.h:
// a perturbation's growth on the scene's linearisation along the run, against the exact
// flow's), per step and per f-evaluation, beside the limit from the method's stability
// function where one is known. Progress (a
// terminal, after 2 s): the search's runs done of those expected.
#include <cmath>
#include <ostream>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "experiments/simulation.h"
#include "experiments/metrics/stability.h"
#include "support/errors.h"
#include "support/format.h"
#include "support/output_file.h"

namespace solverlab {

void define_stability(CLI::App& c) {
  add_problem(c);
  add_required(c, "--solver", "SPEC", "a solver, NAME[:option=value,...] (`solverlab list`)");
  add_option(c, "--steps", "N", "steps per run: stability is boundedness over N steps, not over a horizon",
             std::to_string(StabilityRequest{}.steps));
  add_settings(c);
  add_choice(c, "--format", {"text", "json"}, "how the result is written");
  add_output(c, "the result");
  add_quiet(c);
  add_examples(c, {"solverlab stability harmonic --solver rk3",
                   "solverlab stability rope-chain --solver velocity-verlet --set stiffness=1e4",
                   "solverlab stability dahlquist --solver rk4 --steps 4000 --format json"});
}

int command_stability(const Arguments& a) {
  const std::string format = a.choice("format", {"text", "json"});
  StabilityRequest rq;
  rq.problem = a.required("PROBLEM");
  rq.settings = a.all("set");
  rq.solver = a.required("solver");
  const long default_steps = rq.steps;
  rq.steps = a.integer("steps", rq.steps, 100);
  // Each run of the search takes --steps steps; the step budget of every run is the
  // documented one (RunOptions::max_steps), which stability has no option to raise.
  if (rq.steps > RunOptions{}.max_steps)
    throw UsageError("stability: --steps=" + *a.value("steps") + " exceeds the step budget of " +
                     std::to_string(RunOptions{}.max_steps) + " steps per run; give --steps=" +
                     std::to_string(default_steps) + " (the default) or up to the budget");
  validate(rq);
  const std::string path = a.value("out").value_or("-");
  check_outputs("stability", {"--out"}, {path}, a.has("force"));
  ProgressLine progress = command_progress(a, "stability");
  const Stability s = stability(rq, progress.report());
  progress.finish();
  OutputFile file(path);
  std::ostream& out = file.stream();
  if (format == "json") {
    out << stability_json(s) << "\n";
    file.commit();
    return 0;
  }
  out << s.solver << " on " << rq.problem << ", " << s.steps << " steps per run\n"
            << round_numbers_in(s.verdict, 4) << "\n";  // for a person: 4 significant digits
  if (s.omega_max_dt_per_f_eval)
    out << "per f-evaluation: omega_max dt / " << *s.f_evals_per_step << " = "
        << format_significant(*s.omega_max_dt_per_f_eval, 4) << "\n";
  if (s.spectral_radius)
    out << "largest spectral radius of the Jacobian along the run at the limit: "
        << format_significant(*s.spectral_radius, 4)
        << (s.omega_max_estimated ? " (the scene declares no highest frequency: this is omega_max)" : "") << "\n";
  if (s.theory)
    out << "from " << s.theory->source << ": "
              << (std::isinf(s.theory->value) ? "no limit (stable on the whole ray)"
                                              : "omega_max dt = " + format_significant(s.theory->value, 4))
              << "\n";
  out << "criterion: " << s.criterion << "\n";
  file.commit();
  return 0;
}

}  // namespace solverlab
