#include "reports/gnuplot.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "experiments/interrupt.h"
#include "experiments/output_file.h"

extern char** environ;  // for posix_spawn

namespace solverlab {

namespace fs = std::filesystem;

std::string gnuplot_script(const Figure& f) {
  std::ostringstream s;
  s << "# " << f.title << "\n# Draws " << f.name << ".png (default) or " << f.name
    << ".svg (gnuplot -e \"fmt='svg'\" " << f.name << ".gp) from " << f.table << ".csv.\n"
    << "if (!exists(\"fmt\")) fmt = 'png'\n"
    << "if (!exists(\"out\")) out = '" << f.name << ".' . fmt\n"
    << "if (fmt eq 'svg') {\n"
    << "  set terminal svg size 1100,720 dynamic enhanced font 'DejaVu Sans,13' background '#ffffff'\n"
    << "} else {\n"
    << "  set terminal pngcairo size 1100,720 enhanced font 'DejaVu Sans,12' background '#ffffff'\n"
    << "}\n"
    << "set output out\n"
    << "set datafile separator ','\n"
    << "set datafile missing 'NA'\n"
    << "data = '" << f.table << ".csv'\n"
    << "set title " << gnuplot_quote(f.title) << " font ',14'\n"
    << "set key outside right top box opaque\n"
    << "set grid lc rgb '#dddddd'\n"
    << "set colorsequence podo\n"
    << f.script << "\n"
    << "unset output\n";
  return s.str();
}

bool gnuplot_available() {
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::string p = path;
  for (size_t start = 0; start <= p.size();) {
    const auto colon = p.find(':', start);
    const std::string dir = p.substr(start, colon - start);
    if (!dir.empty() && ::access((dir + "/gnuplot").c_str(), X_OK) == 0) return true;
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return false;
}

static std::string shell_quote(const std::string& s) {
  std::string r = "'";
  for (char c : s) r += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return r + "'";
}

// Runs `command` with /bin/sh and returns its wait status. Not std::system: it ignores
// SIGINT in the caller while the child runs, and the child would inherit the signal mask
// of experiments/interrupt.h; here the child gets the default mask, so Ctrl-C stops both.
static int run_shell(const std::string& command) {
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&defaults, s);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  const char* argv[] = {"sh", "-c", command.c_str(), nullptr};
  pid_t pid = 0;
  const int error = posix_spawn(&pid, "/bin/sh", nullptr, &attributes,
                                const_cast<char* const*>(argv), environ);
  posix_spawnattr_destroy(&attributes);
  if (error != 0) return -1;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return status;
}

DrawResult draw_figure(const std::string& dir, const Figure& figure) {
  {
    OutputFile script(dir + "/" + figure.name + ".gp");
    script.stream() << gnuplot_script(figure);
    script.commit();
  }
  if (!gnuplot_available()) return {false, "gnuplot not found on PATH"};
  for (const char* fmt : {"png", "svg"}) {
    const std::string final_name = figure.name + "." + fmt;
    const std::string temporary = temporary_name(final_name);
    register_temporary(dir + "/" + temporary);
    const std::string log = dir + "/" + figure.name + ".gnuplot.log";
    const std::string command = "cd " + shell_quote(dir) + " && gnuplot -e " +
                                shell_quote("fmt='" + std::string(fmt) + "'; out='" + temporary + "'") +
                                " " + shell_quote(figure.name + ".gp") + " >" + shell_quote(log) + " 2>&1";
    const int status = run_shell(command);
    std::ifstream in(log);
    std::stringstream message;
    message << in.rdbuf();
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 &&
                    fs::exists(dir + "/" + temporary) && fs::file_size(dir + "/" + temporary) > 0;
    if (!ok) {
      std::error_code ec;
      fs::remove(dir + "/" + temporary, ec);
      unregister_temporary(dir + "/" + temporary);
      std::string text = message.str();
      if (text.size() > 400) text = text.substr(0, 400) + "...";
      return {false, "gnuplot failed on " + figure.name + ".gp (" + fmt + "): " + text};
    }
    std::error_code ec;
    fs::remove(log, ec);
    if (!commit_temporary(dir + "/" + temporary, dir + "/" + final_name))
      return {false, "could not rename " + temporary + " to " + final_name};
  }
  return {true, ""};
}

}  // namespace solverlab
