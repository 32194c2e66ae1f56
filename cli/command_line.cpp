#include "cli/command_line.h"

#include <CLI/CLI.hpp>
#include <map>
#include <set>

#include "cli/commands.h"
#include "experiments/simulation.h"
#include "problems/registry.h"
#include "support/build_info.h"
#include "support/errors.h"
#include "support/format.h"
#include "support/names.h"

namespace solverlab {

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"list", "problems and solvers, one per line", define_list, command_list},
      {"describe", "a problem's parameters, defaults, ranges, state layout and invariants",
       define_describe, command_describe},
      {"run", "one solver on one problem: the trajectory as CSV", define_run, command_run},
      {"score", "error, energy, cost and stability of each run, as JSON or CSV", define_score,
       command_score},
      {"converge", "global error against dt and the fitted order", define_converge, command_converge},
      {"cheapest", "per solver, the largest dt or loosest tol meeting a target error, and its cost",
       define_cheapest, command_cheapest},
      {"stability", "the largest stable dt", define_stability, command_stability},
      {"animate", "an animated GIF of a scene under several solvers, one panel each", define_animate,
       command_animate},
      {"suite", "every experiment: its data, figures and report", define_suite, command_suite},
      {"claims", "the course's claims: expected and observed verdicts (exit 1 on a mismatch)",
       define_claims, command_claims},
      {"report", "the report again from a suite's CSVs (merges shards)", define_report, command_report},
      {"check", "every check the built-in solvers pass, on one solver: PASS/FAIL (exit 1 on a failure)",
       define_check, command_check},
      {"lab", "the lab: lab.html, the solvers live in a browser (needs the wasm build)", define_lab, command_lab},
  };
  return table;
}

static std::string version_text() {
  std::string text = "solverlab";
  for (const auto& [label, value] : build_info(false).items)
    if (label == "solverlab") text += " " + value + "\n";
    else if (label != "suite" && label != "date" && label != "machine") text += label + ": " + value + "\n";
  return text + "CLI11: " + CLI11_VERSION;
}

std::unique_ptr<CLI::App> make_command_line() {
  auto app = std::make_unique<CLI::App>("solverlab: compare time integrators on the particle-systems "
                                        "course's scenes", "solverlab");
  app->set_version_flag("--version", version_text(), "version, commit, build and library versions");
  app->footer("`solverlab COMMAND --help` shows a command's options and examples.\n"
              "Exit codes: 0 success; 1 internal error, a claim not as expected or a check failed;\n2 bad input; "
              "3 a run stopped early on a numerical failure; 4 figures not drawn; 130 interrupted.");
  for (const auto& command : commands()) {
    CLI::App* c = app->add_subcommand(command.name, command.purpose);
    c->allow_extras();  // left-overs are reported below, with a "did you mean"
    command.define(*c);
  }
  return app;
}

namespace {

std::vector<std::string> command_names() {
  std::vector<std::string> names;
  for (const auto& c : commands()) names.push_back(c.name);
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

// An argument the subcommand did not take: an unknown option, or one argument too many.
void refuse_left_overs(const CLI::App& c) {
  const auto left = c.remaining();
  for (const auto& arg : left) {
    if (arg.size() < 2 || arg[0] != '-' || parse_number(arg)) continue;
    std::vector<std::string> names;  // without the dashes, so that they do not count as alike
    for (const CLI::Option* o : c.get_options())
      if (!o->get_lnames().empty() && o->get_lnames().front() != "help") names.push_back(o->get_lnames().front());
    names.push_back("help");
    const std::string name = arg.substr(0, arg.find('='));
    std::string valid, suggestion;
    for (const auto& n : names) valid += (valid.empty() ? "--" : ", --") + n;
    const auto first_letter = name.find_first_not_of('-');  // npos for "--=x": nothing to compare
    const auto close = first_letter == std::string::npos ? std::vector<std::string>{}
                                                         : close_names(name.substr(first_letter), names);
    for (size_t i = 0; i < close.size(); ++i)
      suggestion += (i == 0 ? " did you mean " : i + 1 == close.size() ? " or " : ", ") + ("--" + close[i]);
    throw UsageError(c.get_name() + ": unknown option " + name + ";" + (close.empty() ? "" : suggestion + "?") +
                     " valid: " + valid);
  }
  if (!left.empty())
    throw UsageError(c.get_name() + ": unexpected argument '" + left.front() + "' (see `solverlab " +
                     c.get_name() + " --help`)");
}

// A name given twice where the later one would silently win: a parameter in --set
// (`--set omega=1 --set omega=2`), an option in a solver spec (`euler:iterations=2,
// iterations=3`); and an empty file name (`--out ''`, which would mean standard output).
void refuse_repeated_names(const CLI::App& c) {
  for (const CLI::Option* o : c.get_options()) {
    const std::string option = o->get_lnames().empty() ? "" : "--" + o->get_lnames().front();
    if (option == "--out" || option == "--contacts" || option == "--plan")
      for (const auto& value : o->results())
        if (value.empty())
          throw UsageError(c.get_name() + ": " + option + " is empty; give a file name" +
                           (option == "--out" ? " (or - for standard output)" : ""));
    if (option == "--set") {
      std::map<std::string, std::string> given;
      for (const auto& value : o->results()) {
        const std::string name = value.substr(0, value.find('='));
        if (given.count(name))
          throw UsageError(c.get_name() + ": --set " + name + " given twice ('" + given[name] + "', '" + value +
                           "'); give each parameter once");
        given[name] = value;
      }
    }
    if (option == "--solver")
      for (const auto& spec : o->results()) {
        const auto colon = spec.find(':');
        if (colon == std::string::npos) continue;
        std::set<std::string> names;
        for (const auto& item : split_list(spec.substr(colon + 1))) {
          const std::string name = item.substr(0, item.find('='));
          if (!names.insert(name).second)
            throw UsageError(c.get_name() + ": --solver '" + spec + "' gives " + name +
                             " twice; give each option once");
        }
      }
  }
}

// CLI11's own message, in the project's form: which command, what is wrong, what is valid.
std::string explain(const CLI::App& c, const CLI::ParseError& e) {
  for (const CLI::Option* o : c.get_options())
    if (o->get_multi_option_policy() == CLI::MultiOptionPolicy::Throw && o->get_expected_max() == 1 &&
        o->results().size() > 1)
      return o->get_name() + " given " + std::to_string(o->results().size()) + " times ('" +
             o->results()[0] + "', '" + o->results()[1] + "'); it takes one value";
  std::string message = e.what();
  if (message.find("disallowed flag override") != std::string::npos)
    return "--" + message.substr(0, message.find(' ')) + " is a switch and takes no value";
  if (message.rfind("PROBLEM is required", 0) == 0) {
    std::vector<std::string> names;
    for (const auto& p : problem_registry()) names.push_back(p.name);
    message += "; valid: " + joined(names);
  }
  return message + " (see `solverlab " + c.get_name() + " --help`)";
}

}  // namespace

Invocation parse_command_line(CLI::App& app, const std::vector<std::string>& given) {
  std::vector<std::string> args = given;
  if (!args.empty() && args[0] == "help") {  // `help` and `help COMMAND` are --help
    args.erase(args.begin());
    args.push_back("--help");
  }
  if (!args.empty() && args[0] != "--help" && args[0] != "-h" && args[0] != "--version") {
    const auto names = command_names();
    if (std::find(names.begin(), names.end(), args[0]) == names.end())
      throw UsageError((args[0].rfind("-", 0) == 0 ? "unknown option " : "unknown command ") +
                       ("'" + args[0] + "';") + did_you_mean(args[0], names) + " valid: " +
                       joined(names) + " (or --help, --version)");
  }
  Invocation invocation;
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 parses from the back
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    throw;
  } catch (const CLI::CallForAllHelp&) {
    throw;
  } catch (const CLI::CallForVersion&) {
    throw;
  } catch (const CLI::ParseError& e) {
    for (const CLI::App* c : app.get_subcommands()) {
      refuse_left_overs(*c);
      throw UsageError(c->get_name() + ": " + explain(*c, e));
    }
    throw UsageError(e.what());
  }
  for (const CLI::App* c : app.get_subcommands()) {
    refuse_left_overs(*c);
    refuse_repeated_names(*c);
    for (const auto& command : commands())
      if (c->get_name() == command.name) invocation = {&command, c};
  }
  return invocation;
}

// --- building blocks -------------------------------------------------------------------

void add_option(CLI::App& c, const std::string& name, const std::string& placeholder,
                const std::string& help, const std::string& default_text) {
  c.add_option(name)
      ->description(default_text.empty() ? help : help + " (default: " + default_text + ")")
      ->type_name(placeholder);
}

void add_required(CLI::App& c, const std::string& name, const std::string& placeholder,
                  const std::string& help) {
  c.add_option(name, help)->type_name(placeholder)->required();
}

void add_repeatable(CLI::App& c, const std::string& name, const std::string& placeholder,
                    const std::string& help, bool required) {
  c.add_option(name)
      ->description(help + " (repeatable)")
      ->type_name(placeholder)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->required(required);
}

void add_values(CLI::App& c, const std::string& name, const std::string& placeholder,
                const std::string& help, bool required) {
  c.add_option(name, help)
      ->type_name(placeholder)
      ->expected(1, CLI::detail::expected_max_vector_size)
      ->allow_extra_args()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->required(required);
}

void add_switch(CLI::App& c, const std::string& name, const std::string& help) {
  c.add_flag(name)->description(help)->disable_flag_override();
}

void add_choice(CLI::App& c, const std::string& name, const std::vector<std::string>& choices,
                const std::string& help) {
  CLI::Validator one_of(
      [name, choices](std::string& value) -> std::string {
        if (std::find(choices.begin(), choices.end(), value) != choices.end()) return "";
        return "'" + value + "' is not valid; valid: " + joined(choices);
      },
      "", "one of");
  std::string names;
  for (const auto& choice : choices) names += (names.empty() ? "" : "|") + choice;
  c.add_option(name)
      ->description(help + " (default: " + choices.front() + ")")
      ->type_name(names)
      ->check(one_of);
}

void add_examples(CLI::App& c, const std::vector<std::string>& examples) {
  std::string text = "Examples:";
  for (const auto& e : examples) text += "\n  " + e;
  c.footer(text);
}

void add_problem(CLI::App& c) {
  add_required(c, "PROBLEM", "", "a scene: harmonic, kepler, ... (`solverlab list`)");
}

void add_settings(CLI::App& c) {
  add_repeatable(c, "--set", "NAME=VALUE",
                 "a problem parameter (`solverlab describe PROBLEM` lists them with ranges)");
}

void add_t_end(CLI::App& c) {
  add_option(c, "--t-end", "T", "the horizon: run from t=0 to T");
  add_option(c, "--periods", "N",
             "the horizon as N natural periods of the problem (`solverlab describe` shows it), in place of --t-end");
}

void add_max_steps(CLI::App& c) {
  add_option(c, "--max-steps", "N", "refuse a run of more steps than N (before it starts)",
             std::to_string(RunOptions{}.max_steps));
}

void add_output(CLI::App& c, const std::string& what) {
  add_option(c, "--out", "FILE|-", what + "; - is standard output; a device or FIFO is written in place",
             "-");
  add_switch(c, "--force", "overwrite an existing --out file");
}

void add_quiet(CLI::App& c) {
  add_switch(c, "--quiet", "no progress line (drawn on a terminal's stderr once the work takes over 2 s)");
}

}  // namespace solverlab
