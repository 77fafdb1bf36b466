#include "dustflow/numerics/cubic_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dustflow {
namespace {

/// Catmull-Rom weights w[k] for nodes -1..2 at fraction t in [0,1].
[[gnu::always_inline]] inline void cubicValueWeights(double t, double w[4]) {
  const double t2 = t * t, t3 = t2 * t;
  w[0] = 0.5 * (-t3 + 2 * t2 - t);
  w[1] = 0.5 * (3 * t3 - 5 * t2 + 2);
  w[2] = 0.5 * (-3 * t3 + 4 * t2 + t);
  w[3] = 0.5 * (t3 - t2);
}

/// The weights and their derivatives dw[k] = dw_k/dt.
[[gnu::always_inline]] inline void cubicWeights(double t, double w[4], double dw[4]) {
  cubicValueWeights(t, w);
  const double t2 = t * t;
  dw[0] = 0.5 * (-3 * t2 + 4 * t - 1);
  dw[1] = 0.5 * (9 * t2 - 10 * t);
  dw[2] = 0.5 * (-9 * t2 + 8 * t + 1);
  dw[3] = 0.5 * (3 * t2 - 2 * t);
}

}  // namespace

UniformCubicGrid2D::UniformCubicGrid2D(double x0, double x1, int nx, double y0, double y1, int ny,
                                       std::vector<double> data, bool even_in_y)
    : x0_(x0), nx_(nx), y0_(y0), ny_(ny), data_(std::move(data)), even_in_y_(even_in_y) {
  if (nx < 4 || ny < 4 || !(x1 > x0) || !(y1 > y0)) {
    throw std::invalid_argument("UniformCubicGrid2D: need >= 4 nodes per axis and increasing axes");
  }
  if (data_.size() != static_cast<size_t>(nx) * ny) {
    throw std::invalid_argument("UniformCubicGrid2D: data size does not match nx*ny");
  }
  dx_ = (x1 - x0) / (nx - 1);
  dy_ = (y1 - y0) / (ny - 1);
}

double UniformCubicGrid2D::at(int ix, int iy) const {
  // Ghost nodes: mirror in y at y0 when even, otherwise linear extrapolation.
  if (iy < 0) {
    if (even_in_y_) return at(ix, -iy);
    return 2 * at(ix, 0) - at(ix, 1);
  }
  if (iy >= ny_) return 2 * at(ix, ny_ - 1) - at(ix, ny_ - 2);
  if (ix < 0) return 2 * at(0, iy) - at(1, iy);
  if (ix >= nx_) return 2 * at(nx_ - 1, iy) - at(nx_ - 2, iy);
  return data_[static_cast<size_t>(ix) * ny_ + iy];
}

// The 4 x 4 nodes around cell (ix, iy): straight from the data inside the grid, through the
// ghost rules of at() at its edges (the same values either way).
void UniformCubicGrid2D::stencil(int ix, int iy, double f[4][4]) const {
  if (ix >= 1 && ix + 2 < nx_ && iy >= 1 && iy + 2 < ny_) {
    const double* p = data_.data() + static_cast<size_t>(ix - 1) * ny_ + (iy - 1);
    for (int a = 0; a < 4; ++a, p += ny_)
      for (int b = 0; b < 4; ++b) f[a][b] = p[b];
    return;
  }
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) f[a][b] = at(ix - 1 + a, iy - 1 + b);
}

GridValue UniformCubicGrid2D::evaluate(double x, double y) const {
  const double fx = (x - x0_) / dx_, fy = (y - y0_) / dy_;
  const int ix = std::clamp(static_cast<int>(std::floor(fx)), 0, nx_ - 2);
  const int iy = std::clamp(static_cast<int>(std::floor(fy)), 0, ny_ - 2);
  const double tx = fx - ix, ty = fy - iy;
  double wx[4], dwx[4], wy[4], dwy[4], f[4][4];
  cubicWeights(tx, wx, dwx);
  cubicWeights(ty, wy, dwy);
  stencil(ix, iy, f);
  GridValue out;
  for (int a = 0; a < 4; ++a) {
    double row = 0.0, drow = 0.0;
    for (int b = 0; b < 4; ++b) {
      row += wy[b] * f[a][b];
      drow += dwy[b] * f[a][b];
    }
    out.value += wx[a] * row;
    out.d_dx += dwx[a] * row;
    out.d_dy += wx[a] * drow;
  }
  out.d_dx /= dx_;
  out.d_dy /= dy_;
  return out;
}

double UniformCubicGrid2D::value(double x, double y) const {
  const double fx = (x - x0_) / dx_, fy = (y - y0_) / dy_;
  const int ix = std::clamp(static_cast<int>(std::floor(fx)), 0, nx_ - 2);
  const int iy = std::clamp(static_cast<int>(std::floor(fy)), 0, ny_ - 2);
  double wx[4], wy[4], f[4][4];
  cubicValueWeights(fx - ix, wx);
  cubicValueWeights(fy - iy, wy);
  stencil(ix, iy, f);
  double out = 0.0;
  for (int a = 0; a < 4; ++a) {
    double row = 0.0;
    for (int b = 0; b < 4; ++b) row += wy[b] * f[a][b];
    out += wx[a] * row;
  }
  return out;
}

}  // namespace dustflow
