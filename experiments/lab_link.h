// The settings a trajectory figure or animation was drawn from, as Figure::lab carries them
// (experiments/figure.h, LabLink), so that the report can link it to the same run in the lab.
#pragma once

#include <string>
#include <vector>

#include "experiments/figure.h"

namespace solverlab {

// `settings` as the problem takes them ("masses=10", "contact=event") become the link's
// parameters (name, value); each solver appears once, in the given order.
LabLink lab_link(const std::string& problem, const std::vector<std::string>& settings,
                 const std::vector<std::string>& solvers, double dt, double t_end);

}  // namespace solverlab
