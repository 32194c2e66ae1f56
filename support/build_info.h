// What produced a result: version, commit, compiler and flags, library versions, machine.
#pragma once

#include <string>
#include <vector>

namespace solverlab {

struct BuildInfo {
  std::vector<std::pair<std::string, std::string>> items;  // label, value, in display order
};

BuildInfo build_info(bool quick);
std::string solverlab_version();  // e.g. "0.1.0"

}  // namespace solverlab
