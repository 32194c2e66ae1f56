#include "experiments/output_file.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "experiments/interrupt.h"
#include "problems/parameters.h"

namespace solverlab {

OutputFile::OutputFile(const std::string& path) : path_(path) {
  if (path.empty() || path == "-") {
    to_stdout_ = true;
    return;
  }
  temporary_ = temporary_name(path);
  register_temporary(temporary_);
  file_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!file_) {
    unregister_temporary(temporary_);
    throw UsageError("cannot write '" + path + "' (its folder must exist and be writable)");
  }
  file_.precision(17);
}

OutputFile::~OutputFile() {
  if (!to_stdout_ && !committed_) {
    file_.close();
    std::remove(temporary_.c_str());
    unregister_temporary(temporary_);
  }
}

std::ostream& OutputFile::stream() { return to_stdout_ ? std::cout : file_; }

void OutputFile::commit() {
  if (to_stdout_) {
    std::cout.flush();
    return;
  }
  file_.close();
  if (!file_ || !commit_temporary(temporary_, path_)) {
    std::remove(temporary_.c_str());
    unregister_temporary(temporary_);
    throw std::runtime_error("could not finish writing '" + path_ + "'");
  }
  committed_ = true;
}

}  // namespace solverlab
