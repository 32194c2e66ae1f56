// The lab's address for a figure's settings (experiments/figure.h: LabLink): the query string
// that lab/page/lab.js reads, scene=NAME&p.PARAM=VALUE...&solvers=A,B&dt=DT&t_end=T, each
// value percent-encoded (RFC 3986: all but A-Z a-z 0-9 - . _ ~ and, in the solver list, ',').
// The report links "lab.html?" + it: lab.html beside the report (`solverlab lab --out DIR`).
#pragma once

#include <string>

#include "experiments/figure.h"

namespace solverlab {

std::string lab_query(const LabLink& link);
// "lab.html?" + lab_query(link), relative to the report's folder.
std::string lab_href(const LabLink& link);

}  // namespace solverlab
