#include "support/build_info.h"

#include <gsl/gsl_version.h>
#include <sundials/sundials_config.h>

#include "build_commit.h"  // generated: SOLVERLAB_GIT_COMMIT
#include "build_config.h"  // generated: SOLVERLAB_VERSION, SOLVERLAB_BUILD_TYPE, SOLVERLAB_CXX_FLAGS

#include <Eigen/Core>
#include <boost/version.hpp>
#include <chrono>
#include <ctime>
#include <fstream>
#include <thread>

namespace solverlab {

static std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string solverlab_version() { return SOLVERLAB_VERSION; }
std::string solverlab_source_dir() { return SOLVERLAB_SOURCE_DIR; }

BuildInfo build_info(bool quick, const std::vector<std::string>& only) {
  std::string experiments;
  for (const auto& e : only) experiments += (experiments.empty() ? "" : ", ") + e;
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  BuildInfo b;
  b.items = {
      {"solverlab", std::string(SOLVERLAB_VERSION) + " (commit " + SOLVERLAB_GIT_COMMIT + ")"},
      {"suite", std::string(quick ? "quick (--quick: the CI size)" : "full size") +
                    (only.empty() ? ", every experiment" : ", only " + experiments)},
      {"date", date},
#ifdef __clang__
      {"compiler", std::string("clang ") + __clang_version__},
#else
      {"compiler", std::string("g++ ") + __VERSION__},
#endif
      {"build", std::string(SOLVERLAB_BUILD_TYPE) + ", flags: " + SOLVERLAB_CXX_FLAGS},
      {"Boost", BOOST_LIB_VERSION},
      {"Eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) +
                    "." + std::to_string(EIGEN_MINOR_VERSION)},
      {"GSL", GSL_VERSION},
      {"SUNDIALS", SUNDIALS_VERSION},
      {"machine", std::to_string(std::thread::hardware_concurrency()) + " cores, " + cpu_model()},
  };
  return b;
}

}  // namespace solverlab
