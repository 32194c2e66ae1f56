// An output file that appears under its real name only when complete: it is written
// to a temporary name beside it and renamed into place by commit(). Destroyed without
// commit (an exception, an early return), it removes the temporary, so an interrupted
// run never leaves a truncated file under the real name.
//
// What is at the path decides how it is written (output_target below), so that nothing
// that is not ours is ever replaced:
//   "-", /dev/stdout           standard output;
//   /dev/stderr, /dev/fd/N     that descriptor, written through in place (appending);
//   a device, FIFO or socket   written through in place, never renamed over;
//   a symbolic link            followed: its final target is written (atomically when it
//                              is a regular file or absent) and the link stays a link;
//   a directory                refused (UsageError) before any work;
//   a regular file or nothing  atomically, through a temporary beside the final target.
#pragma once

#include <fstream>
#include <string>
#include <vector>
#include "support/errors.h"

namespace solverlab {

struct OutputTarget {
  enum class Kind { standard_output, in_place, atomic };
  Kind kind = Kind::atomic;
  std::string path;      // the file actually written (symbolic links resolved)
  bool exists = false;   // an existing regular file would be replaced (needs --force)
};
// Classifies `path` as above; throws UsageError for a directory or an unwritable folder.
OutputTarget output_target(const std::string& path);

// The checks of a command's output files, before any work: an existing regular file is
// refused unless `force` ("pass --force"), and two outputs that are one file are refused.
// `option_names` name the options the paths came from (e.g. "--out", "--contacts").
void check_outputs(const std::string& command, const std::vector<std::string>& option_names,
                   const std::vector<std::string>& paths, bool force);

class OutputFile {
 public:
  // Opens the file (or its temporary) at once, so an unwritable destination is reported
  // (as a UsageError) before any work starts. An empty path or "-" means standard output.
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream();
  void commit();  // flush, close, rename into place

 private:
  OutputTarget target_;
  std::string path_, temporary_;
  std::ofstream file_;
  bool committed_ = false;
};

}  // namespace solverlab
