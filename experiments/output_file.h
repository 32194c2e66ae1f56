// An output file that appears under its real name only when complete: it is written
// to a temporary name beside it and renamed into place by commit(). Destroyed without
// commit (an exception, an early return), it removes the temporary, so an interrupted
// run never leaves a truncated file under the real name.
#pragma once

#include <fstream>
#include <string>

namespace solverlab {

class OutputFile {
 public:
  // Opens the temporary file at once, so an unwritable destination is reported (as a
  // UsageError) before any work starts. An empty path or "-" means standard output.
  explicit OutputFile(const std::string& path);
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream();
  void commit();  // flush, close, rename into place

 private:
  std::string path_, temporary_;
  std::ofstream file_;
  bool to_stdout_ = false, committed_ = false;
};

}  // namespace solverlab
