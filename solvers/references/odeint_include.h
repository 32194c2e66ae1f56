// Boost.Odeint 1.74 with Eigen state and uBLAS (rosenbrock4), included in the one order
// that compiles (docs/library-traps.md: odeint.hpp first, then external/eigen/eigen.hpp), as a
// system header so that the library's own warnings do not count against ours.
#pragma once
#pragma GCC system_header

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <boost/numeric/ublas/matrix.hpp>
#include <boost/numeric/ublas/vector.hpp>
