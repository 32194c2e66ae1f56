// The command line: CLI11 parses `solverlab COMMAND ...` into one subcommand (one file
// each, cli/command_*.cpp, listed in cli/command_line.cpp), which gives every subcommand
// --help (its options, their defaults, examples) and the program --version. Bad input is
// one UsageError line naming what is valid, with a "did you mean" for a mistyped option,
// before any work starts; main() prints it and exits 2.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cli/arguments.h"

namespace CLI {
class App;
}

namespace solverlab {

struct Command {
  const char* name;
  const char* purpose;                      // one line, shown by `solverlab --help`
  void (*define)(CLI::App& command);        // its positionals, options and examples
  int (*run)(const Arguments& arguments);   // returns the exit code
};

const std::vector<Command>& commands();
std::unique_ptr<CLI::App> make_command_line();

struct Invocation {
  const Command* command = nullptr;  // null: no command given
  const CLI::App* app = nullptr;     // the parsed subcommand
};
// `args` without the program name. Throws UsageError on bad input, and lets CLI11's
// CLI::CallForHelp / CLI::CallForVersion through (the caller prints them, exit 0).
Invocation parse_command_line(CLI::App& app, const std::vector<std::string>& args);

// Building blocks of the subcommands' definitions. `name` is the long option ("--dt") or,
// in capitals, a positional; `placeholder` is what --help shows for its value.
void add_option(CLI::App& c, const std::string& name, const std::string& placeholder,
                const std::string& help, const std::string& default_text = "");
void add_required(CLI::App& c, const std::string& name, const std::string& placeholder,
                  const std::string& help);
void add_repeatable(CLI::App& c, const std::string& name, const std::string& placeholder,
                    const std::string& help, bool required = false);
// One or more values after the option (--from A B C), also repeated (--from A --from B).
void add_values(CLI::App& c, const std::string& name, const std::string& placeholder,
                const std::string& help, bool required = false);
void add_switch(CLI::App& c, const std::string& name, const std::string& help);
// One of `choices`, the first being the default.
void add_choice(CLI::App& c, const std::string& name, const std::vector<std::string>& choices,
                const std::string& help);
void add_examples(CLI::App& c, const std::vector<std::string>& examples);
// The options several subcommands share, with one wording.
void add_problem(CLI::App& c);
void add_settings(CLI::App& c);                    // --set NAME=VALUE...
void add_t_end(CLI::App& c);
void add_max_steps(CLI::App& c);
void add_output(CLI::App& c, const std::string& what);  // --out FILE|-, --force
void add_quiet(CLI::App& c);  // a single command's --quiet (commands.h: command_progress)

}  // namespace solverlab
