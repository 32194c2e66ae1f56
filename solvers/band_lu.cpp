#include "solvers/band_lu.h"

#include <sundials/sundials_band.h>

#include <cmath>

namespace solverlab {

bool BandLU::factor() {
  const sunindextype n = matrix_.size();
  if (SUNDlsMat_bandGBTRF(matrix_.columns(), n, matrix_.upper(), matrix_.lower(), matrix_.storage_upper(),
                          pivots_.data()) != 0)
    return false;  // the 1-based column of a zero pivot
  for (int j = 0; j < n; ++j)
    if (!std::isfinite(matrix_.at(j, j))) return false;
  return true;
}

void BandLU::solve(Eigen::VectorXd& x) {
  SUNDlsMat_bandGBTRS(matrix_.columns(), matrix_.size(), matrix_.storage_upper(), matrix_.lower(),
                      pivots_.data(), x.data());
}

}  // namespace solverlab
