#include "dustflow/radiative_transfer/grey_rt_medium.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dustflow::rt {

namespace {
// Nodes from `start` moving by +h (dir = +1) or -h (dir = -1) with geometric growth, up to the
// end value `end` (excluded; the caller adds it). The last gap is at least half a step.
std::vector<double> growingSide(double start, double end, double h, double growth, int dir) {
  std::vector<double> out;
  double x = start;
  for (int guard = 0; guard < 100000; ++guard) {
    const double next = x + dir * h;
    if (dir * (end - next) < 0.5 * h) break;
    out.push_back(next);
    x = next;
    h *= growth;
  }
  return out;
}
}  // namespace

std::vector<double> stretchedAxis(double lo, double hi, double focus, double h_min, double growth) {
  if (!(hi > lo) || !(h_min > 0.0) || !(growth >= 1.0)) {
    throw std::invalid_argument("stretchedAxis: need hi > lo, h_min > 0 and growth >= 1");
  }
  focus = std::clamp(focus, lo, hi);
  std::vector<double> nodes;
  auto down = growingSide(focus, lo, h_min, growth, -1);
  nodes.push_back(lo);
  for (auto it = down.rbegin(); it != down.rend(); ++it) nodes.push_back(*it);
  if (focus - nodes.back() > 0.5 * h_min && hi - focus > 0.5 * h_min) nodes.push_back(focus);
  for (double x : growingSide(nodes.back(), hi, h_min, growth, +1)) nodes.push_back(x);
  nodes.push_back(hi);
  return nodes;
}

std::vector<double> fineThenGrowingAxis(double lo, double fine_end, double hi, double h_fine,
                                        double growth) {
  if (!(hi > lo) || !(h_fine > 0.0) || !(growth >= 1.0)) {
    throw std::invalid_argument("fineThenGrowingAxis: need hi > lo, h_fine > 0, growth >= 1");
  }
  fine_end = std::clamp(fine_end, lo, hi);
  std::vector<double> nodes;
  const int n_fine = std::max(1, static_cast<int>(std::ceil((fine_end - lo) / h_fine - 1e-9)));
  const double h = (fine_end - lo) / n_fine;
  for (int k = 0; k <= n_fine; ++k) nodes.push_back(lo + k * (fine_end - lo) / n_fine);
  if (hi - fine_end > 1e-12) {
    for (double x : growingSide(fine_end, hi, h * growth, growth, +1)) nodes.push_back(x);
    nodes.push_back(hi);
  }
  return nodes;
}

int locateCell(const std::vector<double>& nodes, double x) {
  const int n = static_cast<int>(nodes.size());
  const auto it = std::upper_bound(nodes.begin(), nodes.end(), x);
  return std::clamp(static_cast<int>(it - nodes.begin()) - 1, 0, n - 2);
}

// --- AxisIndex --------------------------------------------------------------------------------

AxisIndex::AxisIndex(const std::vector<double>* nodes) : nodes_(nodes) {
  const std::vector<double>& v = *nodes_;
  double h_min = v.back() - v.front();
  for (std::size_t i = 1; i < v.size(); ++i) h_min = std::min(h_min, v[i] - v[i - 1]);
  const double span = v.back() - v.front();
  const std::size_t n_buckets =
      std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(span / h_min)), 1, 1 << 16);
  lo_ = v.front();
  inv_width_ = static_cast<double>(n_buckets) / span;
  start_.resize(n_buckets + 1);
  for (std::size_t k = 0; k <= n_buckets; ++k)
    start_[k] = locateCell(v, lo_ + static_cast<double>(k) / inv_width_);
}

int AxisIndex::locate(double x) const {
  const std::vector<double>& v = *nodes_;
  const int last = static_cast<int>(v.size()) - 2;
  const double f = (x - lo_) * inv_width_;
  if (!(f >= 0.0)) return f < 0.0 ? 0 : locateCell(v, x);  // below the axis; NaN as before
  if (f >= static_cast<double>(start_.size() - 1)) return locateCell(v, x);
  int i = start_[static_cast<std::size_t>(f)];
  while (i < last && v[i + 1] <= x) ++i;  // the bucket edge is approximate: correct both ways
  while (i > 0 && v[i] > x) --i;
  return i;
}

// --- MeridionalGrid ---------------------------------------------------------------------------

MeridionalGrid::MeridionalGrid(std::vector<double> rho_nodes, std::vector<double> s_nodes)
    : rho_(std::move(rho_nodes)), s_(std::move(s_nodes)) {
  auto check = [](const std::vector<double>& v, const char* what) {
    if (v.size() < 2) throw std::invalid_argument(std::string("MeridionalGrid: ") + what + " needs >= 2 nodes");
    for (size_t i = 1; i < v.size(); ++i)
      if (!(v[i] > v[i - 1])) throw std::invalid_argument(std::string("MeridionalGrid: ") + what + " not increasing");
  };
  check(rho_, "rho axis");
  check(s_, "s axis");
  rho_index_ = AxisIndex(&rho_);
  s_index_ = AxisIndex(&s_);
}

MeridionalGrid::MeridionalGrid(const MeridionalGrid& other)
    : MeridionalGrid(other.rho_, other.s_) {}

MeridionalGrid& MeridionalGrid::operator=(const MeridionalGrid& other) {
  if (this != &other) {
    rho_ = other.rho_;
    s_ = other.s_;
    rho_index_ = AxisIndex(&rho_);
    s_index_ = AxisIndex(&s_);
  }
  return *this;
}

MeridionalGrid::Stencil MeridionalGrid::stencil(double rho, double s) const {
  int i = 0, j = 0;
  locate(rho, s, i, j);
  return stencilIn(i, j, rho, s);
}

MeridionalGrid::Stencil MeridionalGrid::stencilIn(int i, int j, double rho, double s) const {
  const double u = std::clamp((rho - rho_[i]) / (rho_[i + 1] - rho_[i]), 0.0, 1.0);
  const double v = std::clamp((s - s_[j]) / (s_[j + 1] - s_[j]), 0.0, 1.0);
  Stencil st;
  st.node[0] = index(i, j);
  st.node[1] = index(i, j + 1);
  st.node[2] = index(i + 1, j);
  st.node[3] = index(i + 1, j + 1);
  st.weight[0] = (1 - u) * (1 - v);
  st.weight[1] = (1 - u) * v;
  st.weight[2] = u * (1 - v);
  st.weight[3] = u * v;
  return st;
}

double MeridionalGrid::interpolate(const std::vector<double>& v, double rho, double s) const {
  const Stencil st = stencil(rho, s);
  double out = 0.0;
  for (int k = 0; k < 4; ++k) out += st.weight[k] * v[st.node[k]];
  return out;
}

void MeridionalGrid::cellSize(double rho, double s, double& d_rho, double& d_s) const {
  const int i = rho_index_.locate(rho), j = s_index_.locate(s);
  d_rho = rho_[i + 1] - rho_[i];
  d_s = s_[j + 1] - s_[j];
}

// --- DustBounds -------------------------------------------------------------------------------

double DustBounds::enclosingRadius() const { return rho_hi * std::sqrt(1.0 + s_hi * s_hi); }

double DustBounds::distanceTo(double rho, double abs_z) const {
  if (contains(rho, abs_z)) return 0.0;
  const double px[4] = {rho_lo, rho_hi, rho_hi, rho_lo};
  const double py[4] = {0.0, 0.0, s_hi * rho_hi, s_hi * rho_lo};
  double best = 1e300;
  for (int k = 0; k < 4; ++k) {
    const double ax = px[k], ay = py[k], bx = px[(k + 1) % 4], by = py[(k + 1) % 4];
    const double ex = bx - ax, ey = by - ay, len2 = ex * ex + ey * ey;
    const double t = len2 > 0 ? std::clamp(((rho - ax) * ex + (abs_z - ay) * ey) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(rho - ax - t * ex, abs_z - ay - t * ey));
  }
  return best;
}

// --- GreyMedium -------------------------------------------------------------------------------

GreyMedium::GreyMedium(Opacity kappa_rho, DustBounds bounds, double star_radius)
    : kappa_rho_(std::move(kappa_rho)), bounds_(bounds), star_radius_(star_radius) {
  if (!(bounds_.rho_hi > bounds_.rho_lo) || bounds_.rho_lo < 0.0 || !(bounds_.s_hi > 0.0)) {
    throw std::invalid_argument("GreyMedium: bad dust bounds");
  }
}

GreyMedium::GreyMedium(const GreyMedium& reference, double scale)
    : kappa_rho_(reference.kappa_rho_),
      bounds_(reference.bounds_),
      star_radius_(reference.star_radius_),
      scaled_(true),
      scale_(reference.scaled_ ? scale * reference.scale_ : scale) {}

// --- RadialOpticalDepth -----------------------------------------------------------------------

RadialOpticalDepth::RadialOpticalDepth(const GreyMedium& medium, double d_rho, int n_s, int substeps) {
  const DustBounds& b = medium.bounds();
  if (substeps < 2 || substeps % 2) throw std::invalid_argument("RadialOpticalDepth: even substeps >= 2");
  if (n_s < 2 || !(d_rho > 0.0)) throw std::invalid_argument("RadialOpticalDepth: bad table size");
  rho0_ = b.rho_lo;
  n_rho_ = static_cast<int>(std::ceil((b.rho_hi - b.rho_lo) / d_rho)) + 1;
  d_rho_ = (b.rho_hi - b.rho_lo) / (n_rho_ - 1);
  n_s_ = n_s;
  d_s_ = b.s_hi / (n_s_ - 1);
  tiles_s_ = (n_s_ + 7) / 8;
  data_.assign(static_cast<size_t>((n_rho_ + 7) / 8) * tiles_s_ * 64, 0.0);
  for (int j = 0; j < n_s_; ++j) {
    const double s = j * d_s_, dl = std::sqrt(1.0 + s * s);
    const double h = d_rho_ / substeps;
    // Evaluate inside the closed wedge: nudge the top row just below s_hi.
    const double s_eval = (j == n_s_ - 1) ? s * (1.0 - 1e-12) : s;
    auto k = [&](double rho) { return medium.opacity(rho, s_eval * rho) * dl; };
    double tau = 0.0;
    for (int i = 1; i < n_rho_; ++i) {
      const double a = rho0_ + (i - 1) * d_rho_;
      double sum = k(a) + k(a + d_rho_);
      for (int q = 1; q < substeps; ++q) sum += (q % 2 ? 4.0 : 2.0) * k(a + q * h);
      tau += sum * h / 3.0;
      data_[at(i, j)] = tau;
    }
  }
}

double RadialOpticalDepth::tau(double rho, double z) const {
  if (data_.empty() || !(rho > rho0_)) return 0.0;
  const double s = std::abs(z) / rho;
  const double fs = s / d_s_;
  if (fs > n_s_ - 1) return 0.0;
  const double fr = std::min((rho - rho0_) / d_rho_, static_cast<double>(n_rho_ - 1));
  const int i = std::min(static_cast<int>(fr), n_rho_ - 2), j = std::min(static_cast<int>(fs), n_s_ - 2);
  const double u = fr - i, v = fs - j;
  const double t00 = data_[at(i, j)], t01 = data_[at(i, j + 1)];
  const double t10 = data_[at(i + 1, j)], t11 = data_[at(i + 1, j + 1)];
  return (1 - u) * ((1 - v) * t00 + v * t01) + u * ((1 - v) * t10 + v * t11);
}

double RadialOpticalDepth::columnTau(double s) const {
  if (data_.empty()) return 0.0;
  const double fs = std::abs(s) / d_s_;
  if (fs > n_s_ - 1) return 0.0;
  const int j = std::min(static_cast<int>(fs), n_s_ - 2);
  const double v = fs - j;
  return (1 - v) * data_[at(n_rho_ - 1, j)] + v * data_[at(n_rho_ - 1, j + 1)];
}

// --- StellarIntensity -------------------------------------------------------------------------

double StellarIntensity::attenuation(double rho, double z) const {
  if (!enabled_) return 0.0;
  return tau_ ? std::exp(-tau_->tau(rho, z)) : 1.0;
}

double StellarIntensity::meanIntensity(double rho, double z) const {
  if (!enabled_) return 0.0;
  const double r2 = rho * rho + z * z;
  return attenuation(rho, z) / (4.0 * r2);
}

}  // namespace dustflow::rt
