#include "dustflow/physics/field_tau_disc.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "dustflow/core/input_error.h"
#include "dustflow/core/units.h"

namespace dustflow {

namespace {

const std::vector<double>& tauOf(const RadiationFieldTable& t) {
  if (t.tau.empty())
    throw InputError("disc.tau_source = \"field\" needs a field file with a 'tau' variable "
                     "(dustflow radfield writes one)");
  return t.tau;
}

/// τ at or below this counts as no dust along a table edge (τ = 0 beyond it is then exact).
constexpr double kDustFreeTau = 1e-6;

}  // namespace

FieldTauDisc::FieldTauDisc(std::unique_ptr<DiscEnvironment> disc, const RadiationFieldTable& t,
                           const FieldPlacement& pl)
    : disc_(std::move(disc)), tau_(t, pl, tauOf(t)) {
  const std::vector<double>& x = tau_.grid().x();  // ln(r / R*)
  const std::vector<double>& th = tau_.grid().y();  // mirrored colatitude [rad]
  r_min_rstar_ = std::exp(x.front());
  r_max_rstar_ = std::exp(x.back());
  theta_min_rad_ = th.front();
  for (std::size_t j = 0; j < t.nTheta(); ++j)
    tau_inner_edge_ = std::max(tau_inner_edge_, t.at(t.tau, 0, j));
  // The edge nearest the pole: the smallest colatitude of either hemisphere's data.
  const double pole_distance_front = t.theta.front(), pole_distance_back = constants::kPi - t.theta.back();
  const std::size_t j_top = pole_distance_front <= pole_distance_back ? 0 : t.nTheta() - 1;
  for (std::size_t i = 0; i < t.nR(); ++i)
    tau_top_edge_ = std::max(tau_top_edge_, t.at(t.tau, i, j_top));
}

double FieldTauDisc::fieldTau(double rho, double z, double d_tau[2]) const {
  const double tau = tau_.evaluate(rho, z, d_tau);
  if (tau >= 0.0) return tau;
  if (d_tau) d_tau[0] = d_tau[1] = 0.0;  // a rounding undershoot below τ = 0
  return 0.0;
}

DiscSample FieldTauDisc::sample(double rho, double z, double t) const {
  DiscSample s = disc_->sample(rho, z, t);
  s.tau = fieldTau(rho, z, s.d_tau);
  return s;
}

DiscConditions FieldTauDisc::conditions(double rho, double z, double t) const {
  DiscConditions c = disc_->conditions(rho, z, t);
  c.tau = fieldTau(rho, z, nullptr);
  return c;
}

double FieldTauDisc::tau(double rho, double z, double /*t*/) const {
  return fieldTau(rho, z, nullptr);
}

std::string FieldTauDisc::coverageProblem(double r_min_rstar, double r_max_rstar,
                                          double s_max) const {
  constexpr double kRelative = 1e-9;  // rounding of the placement
  std::ostringstream os;
  os << "the field's tau covers r = " << r_min_rstar_ << "-" << r_max_rstar_
     << " R* and elevations up to " << (0.5 * constants::kPi - theta_min_rad_) * 180.0 / constants::kPi
     << " deg, but the [events] domain ";
  if (r_max_rstar > r_max_rstar_ * (1.0 + kRelative))
    return os.str() + "reaches r_max_rstar = " + std::to_string(r_max_rstar) +
           " R* (tau beyond the table's outer edge is unknown)";
  if (r_min_rstar < r_min_rstar_ * (1.0 - kRelative) && tau_inner_edge_ > kDustFreeTau)
    return os.str() + "reaches in to r_min_rstar = " + std::to_string(r_min_rstar) +
           " R*, and the table's tau along its inner edge is not 0 (up to " +
           std::to_string(tau_inner_edge_) + ")";
  const double theta_domain = std::atan2(1.0, s_max);  // colatitude of |z| = s_max ϱ [rad]
  if (theta_domain < theta_min_rad_ * (1.0 - kRelative) && tau_top_edge_ > kDustFreeTau)
    return os.str() + "reaches up to max_z_over_rho = " + std::to_string(s_max) +
           ", and the table's tau along its top edge is not 0 (up to " +
           std::to_string(tau_top_edge_) + ")";
  return "";
}

}  // namespace dustflow
