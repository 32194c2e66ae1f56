// Numbers as text, one way everywhere: the shortest text that reads back to the same double.
#pragma once

#include <string>

namespace solverlab {

std::string format_number(double x);  // round-trip exact; "nan", "inf", "-inf" when not finite

}  // namespace solverlab
