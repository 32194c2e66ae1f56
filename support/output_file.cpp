#include "support/output_file.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <system_error>

#include "support/interrupt.h"
#include "support/errors.h"

namespace solverlab {

namespace fs = std::filesystem;

namespace {

bool is_descriptor_alias(const fs::path& p) {
  const std::string s = p.lexically_normal().string();
  return s.rfind("/proc/", 0) == 0 || s.rfind("/dev/fd/", 0) == 0;
}

}  // namespace

OutputTarget output_target(const std::string& path) {
  OutputTarget t;
  t.path = path;
  if (path.empty() || path == "-" || path == "/dev/stdout") {
    t.kind = OutputTarget::Kind::standard_output;
    return t;
  }
  // Follow the chain of links one hop at a time: a hop into /proc/*/fd or /dev/fd is a
  // descriptor (/dev/stderr, a pipe or a file behind it), written through, never renamed.
  fs::path p = path;
  std::error_code ec;
  for (int hop = 0; hop < 40 && fs::is_symlink(p, ec); ++hop) {
    if (is_descriptor_alias(p)) break;
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) break;
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  if (is_descriptor_alias(p)) {
    t.kind = OutputTarget::Kind::in_place;
    return t;
  }
  t.path = p.string();
  const fs::file_status st = fs::status(p, ec);
  if (fs::is_directory(st))
    throw UsageError("'" + path + "' is a directory; give the name of a file to write");
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    t.kind = OutputTarget::Kind::in_place;  // a device, FIFO or socket: never replaced
    return t;
  }
  t.exists = fs::exists(st);
  const fs::path folder = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(folder, ec) || ::access(folder.c_str(), W_OK) != 0)
    throw UsageError("cannot write '" + path + "': its folder '" + folder.string() +
                     "' must exist and be writable");
  return t;
}

void check_outputs(const std::string& command, const std::vector<std::string>& option_names,
                   const std::vector<std::string>& paths, bool force) {
  std::vector<OutputTarget> targets;
  for (size_t i = 0; i < paths.size(); ++i) {
    targets.push_back(output_target(paths[i]));
    const OutputTarget& t = targets.back();
    if (t.kind == OutputTarget::Kind::atomic && t.exists && !force)
      throw UsageError(command + ": " + option_names[i] + " '" + paths[i] +
                       "' exists; pass --force to overwrite it");
    for (size_t j = 0; j < i; ++j) {
      const OutputTarget& u = targets[j];
      std::error_code ec;
      bool same = t.kind == u.kind && t.path == u.path;
      if (t.kind == OutputTarget::Kind::standard_output) same = u.kind == t.kind;
      if (!same && t.kind != OutputTarget::Kind::standard_output && u.kind != OutputTarget::Kind::standard_output)
        same = fs::equivalent(t.path, u.path, ec) ||
               fs::weakly_canonical(t.path, ec) == fs::weakly_canonical(u.path, ec);
      // Discarding both into one character device (/dev/null) mixes nothing anyone reads.
      if (same && fs::is_character_file(t.path, ec)) same = false;
      if (same)
        throw UsageError(command + ": " + option_names[j] + " and " + option_names[i] +
                         " name the same file '" + paths[i] + "'; give each its own");
    }
  }
}

OutputFile::OutputFile(const std::string& path) : target_(output_target(path)), path_(path) {
  switch (target_.kind) {
    case OutputTarget::Kind::standard_output:
      return;
    case OutputTarget::Kind::in_place:
      // Appending: a file behind /dev/fd/N keeps what the shell's redirection put there.
      file_.open(target_.path, std::ios::binary | std::ios::app);
      if (!file_) throw UsageError("cannot write '" + path + "'");
      break;
    case OutputTarget::Kind::atomic:
      temporary_ = temporary_name(target_.path);
      register_temporary(temporary_);
      file_.open(temporary_, std::ios::binary | std::ios::trunc);
      if (!file_) {
        unregister_temporary(temporary_);
        throw UsageError("cannot write '" + path + "' (its folder must exist and be writable)");
      }
      break;
  }
  file_.precision(17);
}

OutputFile::~OutputFile() {
  if (target_.kind == OutputTarget::Kind::atomic && !committed_) {
    file_.close();
    std::remove(temporary_.c_str());
    unregister_temporary(temporary_);
  }
}

std::ostream& OutputFile::stream() {
  return target_.kind == OutputTarget::Kind::standard_output ? std::cout : file_;
}

void OutputFile::commit() {
  if (target_.kind == OutputTarget::Kind::standard_output) {
    std::cout.flush();
    return;
  }
  file_.close();
  if (target_.kind == OutputTarget::Kind::in_place) {
    if (!file_) throw std::runtime_error("could not finish writing '" + path_ + "'");
    committed_ = true;
    return;
  }
  if (!file_ || !commit_temporary(temporary_, target_.path)) {
    std::remove(temporary_.c_str());
    unregister_temporary(temporary_);
    throw std::runtime_error("could not finish writing '" + path_ + "'");
  }
  committed_ = true;
}

}  // namespace solverlab
