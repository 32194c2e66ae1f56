// A square band matrix, stored by columns the way SUNDIALS' dense band routines read it
// (sundials_band.h; solvers/band_lu.h factors it in place): column j holds A(i, j) for
// j - storage_upper <= i <= j + lower at columns()[j][i - j + storage_upper]. The storage
// upper bandwidth is min(n - 1, upper + lower): room for the fill-in of partial pivoting.
// Problems fill it (Problem::add_acceleration_jacobian) without knowing who factors it.
// Sized once; nothing allocates after construction.
#pragma once

#include <algorithm>
#include <vector>

namespace solverlab {

class BandMatrix {
 public:
  BandMatrix() = default;
  // A matrix smaller than its band is simply full: the bandwidths are clamped to n - 1.
  BandMatrix(int n, int lower, int upper)
      : n_(n),
        lower_(std::min(lower, n - 1)),
        upper_(std::min(upper, n - 1)),
        storage_upper_(std::min(n - 1, lower_ + upper_)),
        data_(size_t(n) * size_t(storage_upper_ + lower_ + 1), 0.0),
        columns_(size_t(n)) {
    for (int j = 0; j < n_; ++j) columns_[size_t(j)] = data_.data() + size_t(j) * size_t(storage_upper_ + lower_ + 1);
  }
  // The column pointers point into data_: a copy would share them, a move keeps them valid.
  BandMatrix(const BandMatrix&) = delete;
  BandMatrix& operator=(const BandMatrix&) = delete;
  BandMatrix(BandMatrix&&) = default;
  BandMatrix& operator=(BandMatrix&&) = default;

  int size() const { return n_; }
  int lower() const { return lower_; }
  int upper() const { return upper_; }
  int storage_upper() const { return storage_upper_; }

  void set_identity() {
    std::fill(data_.begin(), data_.end(), 0.0);
    for (int j = 0; j < n_; ++j) add(j, j, 1.0);
  }
  // Adds `value` at (i, j), which must lie inside the band (not checked in Release).
  void add(int i, int j, double value) { columns_[size_t(j)][i - j + storage_upper_] += value; }
  double at(int i, int j) const {  // 0 outside the band
    if (i - j > lower_ || j - i > storage_upper_) return 0;
    return columns_[size_t(j)][i - j + storage_upper_];
  }
  double** columns() { return columns_.data(); }

 private:
  int n_ = 0, lower_ = 0, upper_ = 0, storage_upper_ = 0;
  std::vector<double> data_;
  std::vector<double*> columns_;
};

}  // namespace solverlab
