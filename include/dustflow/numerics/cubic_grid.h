#pragma once
// C1 bicubic (Catmull-Rom / cubic-convolution) interpolation on a uniform 2-D grid, with the
// analytic gradient. Used for the τ field, whose τ-surface roots need a smooth interpolant.
#include <cstddef>
#include <vector>

namespace dustflow {

struct GridValue {
  double value = 0.0;
  double d_dx = 0.0;  // derivative along the first axis
  double d_dy = 0.0;  // derivative along the second axis
};

class UniformCubicGrid2D {
 public:
  /// Axis x: nx nodes on [x0, x1]; axis y: ny nodes on [y0, y1]. Data is row-major data[ix*ny+iy].
  /// With `even_in_y`, the field is mirrored about y = y0 (f(y0 - d) = f(y0 + d)), which makes
  /// the y-derivative vanish there (midplane symmetry).
  UniformCubicGrid2D(double x0, double x1, int nx, double y0, double y1, int ny,
                     std::vector<double> data, bool even_in_y);

  /// Value and gradient at (x, y); outside the grid the nearest edge cell is extrapolated
  /// linearly (the caller keeps queries inside).
  GridValue evaluate(double x, double y) const;
  /// The value alone, bitwise equal to evaluate(x, y).value.
  double value(double x, double y) const;

  double x0() const { return x0_; }
  double x1() const { return x0_ + dx_ * (nx_ - 1); }
  double y0() const { return y0_; }
  double y1() const { return y0_ + dy_ * (ny_ - 1); }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double node(int ix, int iy) const { return data_[static_cast<size_t>(ix) * ny_ + iy]; }

 private:
  double at(int ix, int iy) const;
  void stencil(int ix, int iy, double f[4][4]) const;

  double x0_, dx_;
  int nx_;
  double y0_, dy_;
  int ny_;
  std::vector<double> data_;
  bool even_in_y_;
};

}  // namespace dustflow
