// Mie theory for a homogeneous sphere after Bohren & Huffman 1983, App. A (BHMIE), with the
// series length of Wiscombe 1980. Notation as in BH §4.4: ψ_n(x) = x j_n(x), χ_n(x) = −x y_n(x),
// ξ_n = ψ_n − i χ_n, D_n(ρ) = ψ_n'(ρ)/ψ_n(ρ) at ρ = m x, time dependence e^(−iωt), Im m ≥ 0.
#include "dustflow/optics/mie.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "dustflow/core/input_error.h"

namespace dustflow {
namespace {

// Longest D_n recurrence (16 bytes a term): |m x| of any real grain is far below it.
constexpr double kMaxMieTerms = 1e8;

using Complex = std::complex<double>;

/// Wiscombe's series length nstop = x + 4 x^(1/3) + 2 (BH App. A, XSTOP).
int seriesLength(double x) { return static_cast<int>(x + 4.0 * std::cbrt(x) + 2.0); }

/// D_n(ρ) for n = 0..nstop by downward recurrence D_{n−1} = n/ρ − 1/(D_n + n/ρ) (BH eq. 4.89),
/// stable for any complex ρ. It starts from D = 0 at nmx = max(nstop, |ρ| + 8|ρ|^(1/3)) + 15,
/// i.e. past the turning point n ≈ |ρ| by several widths |ρ|^(1/3) of the transition region.
/// BHMIE's max(nstop, |ρ|) + 15 leaves start-up errors of 2.5e-5 in Q_ext at x = 100, m = 1.33
/// (checked against a 40-digit direct Bessel-function evaluation).
template <typename T>
std::vector<T> logarithmicDerivative(T rho, int nstop) {
  const double abs_rho = std::abs(rho);
  const double start = std::max(static_cast<double>(nstop), abs_rho + 8.0 * std::cbrt(abs_rho));
  if (start > kMaxMieTerms) {  // e.g. |m| x = 1e9: a broken table, not a grain
    throw InputError("Mie series for |m x| = " + std::to_string(abs_rho) + " would need " +
                     std::to_string(start) + " terms (" +
                     std::to_string(start * sizeof(T) / 1073741824.0) + " GiB); the limit is " +
                     std::to_string(kMaxMieTerms) +
                     " terms: check the optical constants (n, k) and the grain radius");
  }
  const int nmx = static_cast<int>(start) + 15;
  std::vector<T> d(static_cast<std::size_t>(nmx) + 1, T(0.0));
  for (int n = nmx; n >= 1; --n) {
    const T n_over_rho = static_cast<double>(n) / rho;
    d[n - 1] = n_over_rho - 1.0 / (d[n] + n_over_rho);
  }
  d.resize(static_cast<std::size_t>(nstop) + 1);
  return d;
}

/// Riccati–Bessel ψ_n(x), χ_n(x). χ_n and ψ_n for n ≤ x use the upward recurrence
/// f_n = (2n−1)/x f_{n−1} − f_{n−2} (BH eq. 4.89). Where ψ_n decays (n > x) upward recurrence
/// loses digits, so there ψ_n = ψ_{n−1} / (D_n(x) + n/x) with the real D_n(x) from downward
/// recurrence; ψ_{n−1} has no zeros for n > x, so the ratio is well conditioned.
class RiccatiBessel {
 public:
  RiccatiBessel(double x, int nstop)
      : x_(x),
        d_real_(logarithmicDerivative(x, nstop)),
        psi_prev_(std::cos(x)),
        psi_(std::sin(x)),
        chi_prev_(-std::sin(x)),
        chi_(std::cos(x)) {}

  /// Advances from order n−1 to order n.
  void advance(int n) {
    const double n_over_x = static_cast<double>(n) / x_;
    const double factor = (2.0 * n - 1.0) / x_;
    const double psi_next = n <= x_ ? factor * psi_ - psi_prev_ : psi_ / (d_real_[n] + n_over_x);
    const double chi_next = factor * chi_ - chi_prev_;
    psi_prev_ = psi_;
    psi_ = psi_next;
    chi_prev_ = chi_;
    chi_ = chi_next;
  }
  double x() const { return x_; }
  double psi() const { return psi_; }
  double psiPrev() const { return psi_prev_; }
  Complex xi() const { return {psi_, -chi_}; }
  Complex xiPrev() const { return {psi_prev_, -chi_prev_}; }

 private:
  double x_;
  std::vector<double> d_real_;
  double psi_prev_, psi_, chi_prev_, chi_;
};

/// One scattering coefficient a_n (mu = m) or b_n (mu = 1/m) from BH eq. 4.88 in D_n form:
/// [(D_n/mu + n/x) ψ_n − ψ_{n−1}] / [(D_n/mu + n/x) ξ_n − ξ_{n−1}].
Complex coefficient(Complex d_over_mu, int n, const RiccatiBessel& rb) {
  const Complex factor = d_over_mu + static_cast<double>(n) / rb.x();
  return (factor * rb.psi() - rb.psiPrev()) / (factor * rb.xi() - rb.xiPrev());
}

/// Partial sums of BH eqs. 4.61, 4.62 and the asymmetry sum (BH p. 120).
struct MieSums {
  double ext = 0.0;
  double sca = 0.0;
  double asym = 0.0;
};

void addTerm(int n, Complex a, Complex b, Complex a_prev, Complex b_prev, MieSums& sums) {
  const double fn = n;
  sums.ext += (2.0 * fn + 1.0) * (a.real() + b.real());
  sums.sca += (2.0 * fn + 1.0) * (std::norm(a) + std::norm(b));
  sums.asym += (2.0 * fn + 1.0) / (fn * (fn + 1.0)) * (a * std::conj(b)).real();
  if (n > 1) {
    sums.asym +=
        (fn - 1.0) * (fn + 1.0) / fn * (a_prev * std::conj(a) + b_prev * std::conj(b)).real();
  }
}

MieSums seriesSums(double x, Complex m) {
  const int nstop = seriesLength(x);
  const std::vector<Complex> d = logarithmicDerivative(m * x, nstop);
  RiccatiBessel rb(x, nstop);
  MieSums sums;
  Complex a_prev, b_prev;
  for (int n = 1; n <= nstop; ++n) {
    rb.advance(n);
    const Complex a = coefficient(d[n] / m, n, rb);
    const Complex b = coefficient(d[n] * m, n, rb);
    addTerm(n, a, b, a_prev, b_prev, sums);
    a_prev = a;
    b_prev = b;
  }
  return sums;
}

}  // namespace

MieResult mieSphere(double x, std::complex<double> m) {
  if (!(x > 0.0) || !std::isfinite(x)) {
    throw std::invalid_argument("mieSphere: size parameter x must be positive and finite");
  }
  if (m.imag() < 0.0 || m == Complex(0.0, 0.0) || !std::isfinite(std::abs(m))) {
    throw std::invalid_argument("mieSphere: refractive index needs Im m >= 0 and m != 0");
  }
  const MieSums sums = seriesSums(x, m);
  MieResult r;
  r.q_ext = 2.0 / (x * x) * sums.ext;  // BH eq. 4.62
  r.q_sca = 2.0 / (x * x) * sums.sca;  // BH eq. 4.61
  r.q_abs = r.q_ext - r.q_sca;
  r.g = r.q_sca > 0.0 ? 4.0 / (x * x * r.q_sca) * sums.asym : 0.0;
  r.q_pr = r.q_ext - r.g * r.q_sca;
  return r;
}

}  // namespace dustflow
