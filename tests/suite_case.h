// Running one case of a suite experiment from a test, by its id.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "experiments/experiment.h"

namespace solverlab::testing {

inline std::vector<CsvRow> run_case(const std::string& experiment, const std::string& id,
                                    bool quick = true) {
  for (const auto& c : find_experiment(experiment).cases(SuiteConfig{quick}))
    if (c.id == id) return c.run();
  ADD_FAILURE() << "experiment " << experiment << " has no case " << id;
  return {};
}

}  // namespace solverlab::testing
