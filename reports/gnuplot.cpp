#include "reports/gnuplot.h"

#include <fcntl.h>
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

#include "reports/figure_gnuplot.h"
#include "support/interrupt.h"
#include "support/output_file.h"

extern char** environ;  // for posix_spawn

namespace solverlab {

namespace fs = std::filesystem;

std::string gnuplot_script(const Figure& f) {
  std::ostringstream s;
  const bool animation = is_animation(f);
  if (animation)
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
  // out='' (how solverlab runs it): the image goes to standard output, which solverlab
  // writes to the file itself and so sees a write error's reason (a full disk).
  s << "if (out eq '') { set output } else { set output out }\n"
    << "set datafile separator ','\n"
    << "set datafile missing 'NA'\n"
    << "data = '" << f.table << ".csv'\n"
    << "set grid lc rgb '#dddddd'\n"
    << "set colorsequence podo\n";
  s << gnuplot_body(f);
  s << "unset output\n";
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

// Starts gnuplot in folder `dir` with `argv`, standard output going to `out_fd` and
// standard error to `log_fd`; returns its process id (-1 if it could not be started, with
// the reason in `why`).
// No shell: every path reaches gnuplot (or chdir) exactly once, as given, so a relative
// folder, a space or a quote in a name means what it says. Not std::system either: that
// ignores SIGINT in the caller while the child runs, and the child would inherit the signal
// mask of support/interrupt.h; here it gets the default mask, so Ctrl-C stops both.
static pid_t start_gnuplot(const std::string& program, const std::string& dir,
                           const std::vector<std::string>& args, int out_fd, int log_fd, std::string& why) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  posix_spawn_file_actions_adddup2(&actions, out_fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, log_fd, STDERR_FILENO);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  // SIGPIPE too: solverlab ignores it (support/output_file.h), and a gnuplot whose reader
  // stopped (a full disk) should end rather than keep drawing.
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) sigaddset(&defaults, s);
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
  return pid;
}

static int wait_for(pid_t pid) {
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

bool is_complete_image(const std::string& format, const std::string& tail) {
  auto ends_with = [&](const std::string& end) {
    return tail.size() >= end.size() && tail.compare(tail.size() - end.size(), end.size(), end) == 0;
  };
  // PNG: the last chunk is IEND, length 0, its CRC AE 42 60 82 (PNG specification,
  // 2nd ed., sections 5.3 and 11.2.5). GIF: the trailer byte 0x3B (GIF89a, section 27).
  if (format == "png") return ends_with(std::string("\0\0\0\0IEND\xAE\x42\x60\x82", 12));
  if (format == "gif") return ends_with("\x3B");
  if (format == "svg") {
    std::string t = tail;
    while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.pop_back();
    return t.size() >= 6 && t.compare(t.size() - 6, 6, "</svg>") == 0;
  }
  return false;
}

namespace {

std::string read_log(std::FILE* log) {
  std::string message;
  std::rewind(log);
  char buffer[512];
  size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, log)) > 0) message.append(buffer, n);
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back()))) message.pop_back();
  if (message.size() > 400) message = message.substr(0, 400) + "...";
  return message;
}

// Draws one format: gnuplot writes the image to a pipe, read here into an OutputFile
// (a temporary renamed into place by commit), which is committed only when gnuplot exited
// 0 and the bytes end as a complete image does. Returns "" or why not; a write error
// (the disk, not gnuplot) throws EnvironmentError.
std::string draw_format(const std::string& program, const std::string& dir, const Figure& figure,
                        const std::string& fmt) {
  const std::string final_name = figure.name + "." + fmt;
  OutputFile image(dir + "/" + final_name);
  // gnuplot's messages, read back only when it fails; unlinked at once, so it never
  // appears among the outputs.
  std::FILE* log = std::tmpfile();
  if (!log) throw environment_error("cannot create a log file for gnuplot", errno);
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) {  // close-on-exec: no other gnuplot holds it open
    const int error_number = errno;
    std::fclose(log);
    throw environment_error("cannot create a pipe for gnuplot", error_number);
  }
  std::string why;
  const pid_t pid = start_gnuplot(program, dir, {"gnuplot", "-e", "fmt='" + fmt + "'; out=''", figure.name + ".gp"},
                                  pipe_fds[1], ::fileno(log), why);
  ::close(pipe_fds[1]);
  std::string tail;  // the last bytes, for is_complete_image
  long bytes = 0;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = pid < 0 ? 0 : ::read(pipe_fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    bytes += n;
    image.stream().write(buffer, n);
    if (!image.stream()) break;  // the file's error: commit() below says why
    tail.append(buffer, size_t(n));
    if (tail.size() > 64) tail.erase(0, tail.size() - 64);
  }
  ::close(pipe_fds[0]);  // a gnuplot still writing gets SIGPIPE and ends
  const int status = pid < 0 ? -1 : wait_for(pid);
  const std::string message = read_log(log);
  std::fclose(log);
  if (!image.stream()) image.commit();  // throws the write error with its reason
  if (pid < 0) return why;
  if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0))
    why = "gnuplot " + describe_status(status);
  else if (bytes == 0)
    why = "gnuplot wrote no " + fmt;
  else if (!is_complete_image(fmt, tail))
    why = "gnuplot wrote an incomplete " + fmt + " (" + std::to_string(bytes) + " bytes)";
  if (!why.empty()) return why + (message.empty() ? "" : ": " + message);
  image.commit();
  return "";
}

}  // namespace

DrawResult draw_figure(const std::string& dir, const Figure& figure) {
  try {
    {
      OutputFile script(dir + "/" + figure.name + ".gp");
      script.stream() << gnuplot_script(figure);
      script.commit();
    }
    const std::string program = gnuplot_path();
    if (program.empty()) return {false, "gnuplot not found on PATH"};
    const std::vector<std::string> formats =
        is_animation(figure) ? std::vector<std::string>{"gif"} : std::vector<std::string>{"png", "svg"};
    for (const std::string& fmt : formats) {
      const std::string why = draw_format(program, dir, figure, fmt);
      if (!why.empty()) return {false, "gnuplot failed on " + figure.name + ".gp (" + fmt + "): " + why};
    }
    return {true, ""};
  } catch (const EnvironmentError& e) {
    // Figures are drawn on the suite's worker threads, whose tasks must not throw
    // (support/parallel.h): a full disk ends the whole run here, said once.
    exit_removing_temporaries(exit_environment_failure, std::string("solverlab: error: ") + e.what() + "\n");
  }
}

}  // namespace solverlab
