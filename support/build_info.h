// What produced a result: version, commit, compiler and flags, library versions, machine.
#pragma once

#include <string>
#include <vector>

namespace solverlab {

struct BuildInfo {
  std::vector<std::pair<std::string, std::string>> items;  // label, value, in display order
};

// `quick` and `only`: the suite's size and its --only experiments (all when empty).
BuildInfo build_info(bool quick, const std::vector<std::string>& only = {});
std::string solverlab_version();  // e.g. "0.1.0"
std::string solverlab_source_dir();  // the source tree it was configured from

}  // namespace solverlab
