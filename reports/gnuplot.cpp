#include "reports/gnuplot.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "support/interrupt.h"
#include "support/output_file.h"

extern char** environ;  // for posix_spawn

namespace solverlab {

namespace fs = std::filesystem;

std::string gnuplot_script(const Figure& f) {
  std::ostringstream s;
  if (f.animation)
    s << "# " << f.title << "\n# Draws the animation " << f.name << ".gif from " << f.table << ".csv.\n"
      << "if (!exists(\"out\")) out = '" << f.name << ".gif'\n"
      << "set terminal gif animate delay " << f.delay << " size " << f.width << "," << f.height
      << " font 'DejaVu Sans,11' background '#ffffff'\n";
  else
    s << "# " << f.title << "\n# Draws " << f.name << ".png (default) or " << f.name
      << ".svg (gnuplot -e \"fmt='svg'\" " << f.name << ".gp) from " << f.table << ".csv.\n"
      << "if (!exists(\"fmt\")) fmt = 'png'\n"
      << "if (!exists(\"out\")) out = '" << f.name << ".' . fmt\n"
      << "if (fmt eq 'svg') {\n"
      << "  set terminal svg size " << f.width << "," << f.height
      << " dynamic enhanced font 'DejaVu Sans,13' background '#ffffff'\n"
      << "} else {\n"
      << "  set terminal pngcairo size " << f.width << "," << f.height
      << " enhanced font 'DejaVu Sans,12' background '#ffffff'\n"
      << "}\n";
  s << "set output out\n"
    << "set datafile separator ','\n"
    << "set datafile missing 'NA'\n"
    << "data = '" << f.table << ".csv'\n"
    << "set title " << gnuplot_quote(f.title) << " font ',14' noenhanced\n"  // plain text: '&' and '_' as written
    << "set key outside right top box opaque\n"
    << "set grid lc rgb '#dddddd'\n"
    << "set colorsequence podo\n"
    << f.script << "\n"
    << "unset output\n";
  return s.str();
}

// gnuplot's absolute path from PATH ("" when missing), found here rather than by
// posix_spawnp, which searches after the child's chdir and would misread a relative entry.
static std::string gnuplot_path() {
  const char* path = std::getenv("PATH");
  if (!path) return "";
  std::string p = path;
  for (size_t start = 0; start <= p.size();) {
    const auto colon = p.find(':', start);
    const std::string dir = p.substr(start, colon - start);
    if (!dir.empty() && ::access((dir + "/gnuplot").c_str(), X_OK) == 0)
      return fs::absolute(dir + "/gnuplot").string();
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  return "";
}

bool gnuplot_available() { return !gnuplot_path().empty(); }

// Runs gnuplot in folder `dir` with `argv`, standard output and error going to `log_fd`,
// and returns its wait status (-1 if it could not be started, with the reason in `why`).
// No shell: every path reaches gnuplot (or chdir) exactly once, as given, so a relative
// folder, a space or a quote in a name means what it says. Not std::system either: that
// ignores SIGINT in the caller while the child runs, and the child would inherit the signal
// mask of support/interrupt.h; here it gets the default mask, so Ctrl-C stops both.
static int run_gnuplot(const std::string& program, const std::string& dir,
                       const std::vector<std::string>& args, int log_fd, std::string& why) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&defaults, s);
  posix_spawnattr_setsigmask(&attributes, &none);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, program.c_str(), &actions, &attributes, argv.data(), environ);
  posix_spawnattr_destroy(&attributes);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) {
    why = std::string("could not start gnuplot in '") + dir + "': " + std::strerror(error);
    return -1;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return status;
}

static std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exit code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("killed by ") + strsignal(WTERMSIG(status));
  return "status " + std::to_string(status);
}

DrawResult draw_figure(const std::string& dir, const Figure& figure) {
  {
    OutputFile script(dir + "/" + figure.name + ".gp");
    script.stream() << gnuplot_script(figure);
    script.commit();
  }
  const std::string program = gnuplot_path();
  if (program.empty()) return {false, "gnuplot not found on PATH"};
  const std::vector<std::string> formats =
      figure.animation ? std::vector<std::string>{"gif"} : std::vector<std::string>{"png", "svg"};
  for (const std::string& fmt : formats) {
    const std::string final_name = figure.name + "." + fmt;
    const std::string temporary = temporary_name(final_name);  // relative to dir
    register_temporary(dir + "/" + temporary);
    // gnuplot's messages, read back only when it fails; unlinked at once, so it never
    // appears among the outputs.
    std::FILE* log = std::tmpfile();
    std::string why;
    const int status =
        log ? run_gnuplot(program, dir, {"gnuplot", "-e", "fmt='" + std::string(fmt) + "'; out='" + temporary + "'",
                                figure.name + ".gp"}, ::fileno(log), why)
            : (why = std::string("cannot create a log file: ") + std::strerror(errno), -1);
    std::string message;
    if (log) {
      std::rewind(log);
      char buffer[512];
      size_t n;
      while ((n = std::fread(buffer, 1, sizeof buffer, log)) > 0) message.append(buffer, n);
      std::fclose(log);
    }
    std::error_code ec;
    const bool ok = status >= 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0 &&
                    fs::exists(dir + "/" + temporary, ec) && fs::file_size(dir + "/" + temporary, ec) > 0;
    if (!ok) {
      fs::remove(dir + "/" + temporary, ec);
      unregister_temporary(dir + "/" + temporary);
      if (why.empty()) why = status >= 0 && !(WIFEXITED(status) && WEXITSTATUS(status) == 0)
                                 ? "gnuplot " + describe_status(status)
                                 : "gnuplot wrote no " + std::string(fmt);
      while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back()))) message.pop_back();
      if (message.size() > 400) message = message.substr(0, 400) + "...";
      return {false, "gnuplot failed on " + figure.name + ".gp (" + fmt + "): " + why +
                         (message.empty() ? "" : ": " + message)};
    }
    if (!commit_temporary(dir + "/" + temporary, dir + "/" + final_name))
      return {false, "could not rename " + temporary + " to " + final_name};
  }
  return {true, ""};
}

}  // namespace solverlab
