#pragma once
// Grey radiative transfer (docs/model.md §7), part 1: the medium. An axisymmetric grey dust
// opacity κρ(ϱ, |z|) confined to a meridional wedge, the meridional (ϱ, s = |z|/ϱ) source grid
// on which the diffuse mean intensity is stored, and the star's attenuated mean intensity
// J* = e^-τ_r / (4 r²) from a tabulated radial optical depth. Lengths in R*, intensities in
// units of the stellar surface intensity σT*⁴/π.
#include <cstddef>
#include <functional>
#include <vector>

namespace dustflow::rt {

/// Nodes of a monotonic axis with the finest spacing `h_min` at `focus`, growing by the factor
/// `growth` per node away from it on both sides, clipped to [lo, hi] (both ends included).
std::vector<double> stretchedAxis(double lo, double hi, double focus, double h_min, double growth);

/// Nodes: uniform spacing `h_fine` on [lo, fine_end], then growing by `growth` up to `hi`.
std::vector<double> fineThenGrowingAxis(double lo, double fine_end, double hi, double h_fine,
                                        double growth);

/// Index i with nodes[i] <= x < nodes[i+1], clamped to [0, n-2].
int locateCell(const std::vector<double>& nodes, double x);

/// locateCell() on a fixed axis in O(1): a uniform table of buckets no wider than the finest
/// node spacing gives a starting index, corrected by at most a few comparisons, so the index is
/// exactly that of locateCell() (the ray marcher looks up two axes at every step).
class AxisIndex {
 public:
  AxisIndex() = default;
  explicit AxisIndex(const std::vector<double>* nodes);
  int locate(double x) const;

 private:
  const std::vector<double>* nodes_ = nullptr;
  double lo_ = 0.0, inv_width_ = 0.0;  // first node, 1 / bucket width (axis units)
  std::vector<int> start_;             // locateCell() at each bucket's lower edge
};

/// A tensor grid in (ϱ, s = |z|/ϱ) that spans the dust region. Node (i, j) has index i*ns + j.
class MeridionalGrid {
 public:
  MeridionalGrid(std::vector<double> rho_nodes, std::vector<double> s_nodes);
  MeridionalGrid(const MeridionalGrid& other);
  MeridionalGrid& operator=(const MeridionalGrid& other);

  int nRho() const { return static_cast<int>(rho_.size()); }
  int nS() const { return static_cast<int>(s_.size()); }
  int size() const { return nRho() * nS(); }
  int index(int i, int j) const { return i * nS() + j; }
  const std::vector<double>& rhoNodes() const { return rho_; }
  const std::vector<double>& sNodes() const { return s_; }
  double rhoMin() const { return rho_.front(); }
  double rhoMax() const { return rho_.back(); }
  double sMax() const { return s_.back(); }

  /// Bilinear weights of the four nodes around (ϱ, s), clamped to the grid.
  struct Stencil {
    int node[4];
    double weight[4];
  };
  Stencil stencil(double rho, double s) const;
  /// stencil() in the cell (i, j) that locate(rho, s) gives (the ray marcher keeps it).
  Stencil stencilIn(int i, int j, double rho, double s) const;
  /// The cell (i, j) of (ϱ, s), clamped to the grid (locateCell on each axis).
  void locate(double rho, double s, int& i, int& j) const {
    i = rho_index_.locate(rho);
    j = s_index_.locate(s);
  }
  /// Bilinear interpolation of node values `v` (size() entries).
  double interpolate(const std::vector<double>& v, double rho, double s) const;
  /// Local cell widths (Δϱ, Δs) at (ϱ, s).
  void cellSize(double rho, double s, double& d_rho, double& d_s) const;

 private:
  std::vector<double> rho_, s_;
  AxisIndex rho_index_, s_index_;  // point into rho_ and s_
};

/// Where dust may be: ϱ_lo <= ϱ <= ϱ_hi and |z| <= s_hi ϱ (a wedge in the meridional plane).
struct DustBounds {
  double rho_lo = 0.0, rho_hi = 0.0, s_hi = 0.0;
  bool contains(double rho, double abs_z) const {
    return rho >= rho_lo && rho <= rho_hi && abs_z <= s_hi * rho;
  }
  /// Radius of a sphere about the star containing the whole wedge.
  double enclosingRadius() const;
  /// Lower bound of the 3-D distance from a point at (ϱ, |z|) to the wedge (0 inside). The
  /// meridional-plane distance bounds the 3-D one from below, so a straight step shorter than
  /// this cannot reach dust.
  double distanceTo(double rho, double abs_z) const;
};

/// The grey medium: κρ [1/R*] as a function of (ϱ, |z|) and the bounds that contain it.
/// Outside the bounds the opacity is zero by definition.
class GreyMedium {
 public:
  using Opacity = std::function<double(double rho, double abs_z)>;
  /// `star_radius` > 0: rays that reach this sphere end there (the star is counted in J*).
  GreyMedium(Opacity kappa_rho, DustBounds bounds, double star_radius = 1.0);
  /// The medium `reference` with its opacity multiplied by `scale` (a band's relative
  /// extinction): κρ_scaled = scale κρ, evaluated as one call of the reference's opacity.
  GreyMedium(const GreyMedium& reference, double scale);

  double opacity(double rho, double z) const {
    const double az = z < 0.0 ? -z : z;
    if (!bounds_.contains(rho, az)) return 0.0;
    return scaled_ ? scale_ * kappa_rho_(rho, az) : kappa_rho_(rho, az);
  }
  const DustBounds& bounds() const { return bounds_; }
  double starRadius() const { return star_radius_; }

 private:
  Opacity kappa_rho_;
  DustBounds bounds_;
  double star_radius_;
  bool scaled_ = false;
  double scale_ = 1.0;
};

/// The radial optical depth from the star τ_r(ϱ, |z|), by cumulative Simpson quadrature along
/// the radial rays s = const of a fine uniform (ϱ, s) table over the dust bounds, interpolated
/// bilinearly. τ_r = 0 inside ϱ_lo and above s_hi; constant beyond ϱ_hi (no dust there).
class RadialOpticalDepth {
 public:
  /// Empty table: τ_r = 0 everywhere (no stellar attenuation).
  RadialOpticalDepth() = default;
  RadialOpticalDepth(const GreyMedium& medium, double d_rho, int n_s, int substeps);

  double tau(double rho, double z) const;
  /// τ_r along the ray of slope s at ϱ >= ϱ_hi (the whole dust column).
  double columnTau(double s) const;
  bool empty() const { return data_.empty(); }

 private:
  double rho0_ = 0.0, d_rho_ = 1.0, d_s_ = 1.0;
  int n_rho_ = 0, n_s_ = 0, tiles_s_ = 0;
  // τ_r at (i_rho, j_s) in tiles of 8 × 8 nodes (at()), so that the nearby lookups of a ray's
  // consecutive samples share cache lines.
  std::vector<double> data_;
  std::size_t at(int i, int j) const {
    return ((static_cast<std::size_t>(i >> 3) * tiles_s_ + (j >> 3)) << 6) + ((i & 7) << 3) +
           (j & 7);
  }
};

/// The star's mean intensity J* = e^-τ_r/(4 r²) (point source, docs/model.md §7); with `enabled`
/// false, J* = 0 (no star: test enclosures and slabs).
class StellarIntensity {
 public:
  StellarIntensity(const RadialOpticalDepth* tau, bool enabled) : tau_(tau), enabled_(enabled) {}
  double meanIntensity(double rho, double z) const;
  double attenuation(double rho, double z) const;  // e^-τ_r
  bool enabled() const { return enabled_; }

 private:
  const RadialOpticalDepth* tau_;
  bool enabled_;
};

}  // namespace dustflow::rt
