#include "dustflow/cli/radfield_mixture.h"

#include <chrono>
#include <cstdio>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "dustflow/core/units.h"
#include "dustflow/engine/coverage_warnings.h"
#include "dustflow/optics/optical_constants.h"
#include "dustflow/radiative_transfer/sublimation_rim.h"

namespace dustflow {

bool wantsMixtureField(const RadfieldConfig& rf) {
  return !rf.species.empty() || rf.rim != "fixed";
}

std::vector<double> radfieldBandEdges(const RadfieldConfig& rf) {
  if (!rf.band_edges_um.empty()) return rf.band_edges_um;
  return rt::logBandEdges(rf.lambda_min_um, rf.lambda_max_um, rf.n_bands);
}

std::vector<RadfieldSpecies> mixtureSpecies(const RadfieldConfig& rf) {
  if (!rf.species.empty()) return rf.species;
  RadfieldSpecies medium;
  medium.label = "medium";
  medium.radius_um = rf.grain_radius_um;
  medium.optical_constants = rf.optical_constants;
  return {medium};
}

namespace {

/// The band optics of each species (Mie, from its .lnk) and its share x_s of the reference τ.
/// abundance_basis = "tau": x_s = abundance. "mass": the abundances are dust mass fractions f_s
/// (relative), and the mixture carries P3 eq. 2's τ where every species is present:
/// x_s = f_s κ*_s / Σ_t f_t κ*_t with the stellar-mean extinction per unit mass
/// κ*_s = 3 ⟨Q_ext⟩*_s / (4 a_s ρ_s).
std::vector<rt::MixtureSpecies> speciesOptics(const Config& config,
                                              const std::vector<RadfieldSpecies>& list) {
  const RadfieldConfig& rf = config.radfield;
  const double t_star = config.star.temperature_k;
  const std::vector<double> edges = radfieldBandEdges(rf);
  std::vector<rt::MixtureSpecies> out;
  double sum = 0.0;
  for (const RadfieldSpecies& sp : list) {
    const OpticalConstants oc = readLnk(sp.optical_constants);
    const std::string w = opticsCoverageWarning(oc, t_star);
    if (!w.empty()) std::cerr << "dustflow: warning: species " << sp.label << ": " << w << "\n";
    rt::MixtureSpecies m;
    m.optics = rt::mieBandOptics(oc, sp.radius_um, t_star, edges);
    m.tau_share = rf.abundance_basis == "mass"
                      ? sp.abundance * m.optics.q_ext_star / (sp.radius_um * sp.density_kg_m3)
                      : sp.abundance;
    sum += m.tau_share;
    out.push_back(m);
  }
  if (rf.abundance_basis == "mass")
    for (rt::MixtureSpecies& m : out) m.tau_share /= sum;
  return out;
}

std::vector<rt::SublimationLaw> sublimationLaws(const std::vector<RadfieldSpecies>& list) {
  std::vector<rt::SublimationLaw> laws;
  for (const RadfieldSpecies& sp : list)
    laws.push_back({sp.sublimation == "evaporation", sp.t_sub_k, sp.evaporation_g_k,
                    sp.evaporation_gamma});
  return laws;
}

/// ρ_gas at D = 1 [kg m⁻³]: the key, or P3 eq. 9's 9.5e-9 (2 R☉/R*) (docs/model.md §4).
double gasDensityAtD1_kg_m3(const Config& config) {
  const double rho = config.radfield.gas_density_kg_m3;
  return rho > 0.0 ? rho : 9.5e-9 * (2.0 / config.star.radius_rsun);
}

/// The midplane radius [R*] from which species s is present (its reservoir step times W at
/// least ½) out to the grid's edge; `step` holds the reservoir's rim step at each ϱ node.
double speciesFrontRadius(const rt::MixtureRTResult& f, const std::vector<double>& rho_nodes,
                          const std::vector<double>& step, std::size_t n_s, std::size_t s) {
  const std::size_t n = rho_nodes.size() * n_s;
  double front = std::nan("");
  for (std::size_t i = rho_nodes.size(); i-- > 0;) {
    if (step[i] * f.src_weight[s * n + i * n_s] < 0.5) break;
    front = rho_nodes[i];
  }
  return front;
}

/// The s row of the source grid nearest to `s_value`.
std::size_t nearestRow(const std::vector<double>& s_nodes, double s_value) {
  std::size_t best = 0;
  for (std::size_t j = 1; j < s_nodes.size(); ++j)
    if (std::abs(s_nodes[j] - s_value) < std::abs(s_nodes[best] - s_value)) best = j;
  return best;
}

/// The rim: the τ_r = 1 surface at z/ϱ ≈ 0, 0.05, 0.1 [R*, R_in] and each species' midplane
/// front and temperature where τ_r = 1.
std::string rimReport(const rt::MixtureRTResult& f, const rt::GreyRTSettings& st,
                      const std::vector<RadfieldSpecies>& list, const Config& config,
                      const std::vector<double>& step) {
  const double rin = config.disc.r_in_rstar, t_star = config.star.temperature_k;
  const std::size_t ns = st.s_nodes.size();
  std::ostringstream out;
  out << "rim: tau_r = 1 surface at";
  for (double s : {0.0, 0.05, 0.1}) {
    const std::size_t j = nearestRow(st.s_nodes, s);
    const double r = rt::sourceTauCrossing(f, st.rho_nodes, ns, j, 1.0);
    out << (s > 0.0 ? "," : "") << " z/rho = " << st.s_nodes[j] << ": rho = " << r << " R* ("
        << r / rin << " R_in)";
  }
  out << " (P3: R_in = " << rin << " R*)\n";
  for (std::size_t s = 0; s < list.size(); ++s) {
    const double front = speciesFrontRadius(f, st.rho_nodes, step, ns, s);
    out << "species " << list[s].label << " (" << list[s].radius_um
        << " um): present from rho = " << front << " R* (" << front / rin
        << " R_in) outward on the midplane; T at the midplane tau_r = 1: "
        << t_star * rt::mixtureRimTemperatureRatio(f, s, static_cast<int>(ns)) << " K\n";
  }
  return out.str();
}

/// The source grid's ϱ spacing [R*] at radius `rho` [R*]: that of the cell holding it.
double cellSpacingAt(const std::vector<double>& rho_nodes, double rho) {
  for (std::size_t i = 1; i < rho_nodes.size(); ++i)
    if (rho <= rho_nodes[i]) return rho_nodes[i] - rho_nodes[i - 1];
  return rho_nodes.back() - rho_nodes[rho_nodes.size() - 2];
}

/// Whether the innermost midplane front lies in the source grid's fine cells: a line for the
/// summary, and a warning (returned in `warning`) when its cell is over 4 times the finest
/// spacing, naming the key that moves the fine cells there (radfield.rho_focus_rin).
std::string frontResolution(const rt::MixtureRTResult& f, const rt::GreyRTSettings& st,
                            const Config& config, const std::vector<double>& step,
                            std::size_t n_species, std::string& warning) {
  const double rin = config.disc.r_in_rstar;
  double front = std::nan("");
  for (std::size_t s = 0; s < n_species; ++s) {
    const double r = speciesFrontRadius(f, st.rho_nodes, step, st.s_nodes.size(), s);
    if (!std::isnan(r) && !(r >= front)) front = r;
  }
  if (std::isnan(front)) return "";
  const double cell = cellSpacingAt(st.rho_nodes, front) / rin;
  const double finest = config.radfield.drho_min_rin;
  std::ostringstream out;
  out << "front resolution: the innermost midplane front at " << front / rin
      << " R_in lies in a source cell of " << cell << " R_in (finest " << finest << " R_in at "
      << config.radfield.rho_focus_rin << " R_in)\n";
  bool at_edge = false;  // a species present at the midplane node of the inner edge
  const std::size_t n = st.rho_nodes.size() * st.s_nodes.size();
  for (std::size_t s = 0; s < n_species; ++s) at_edge |= step[0] * f.src_weight[s * n] >= 0.5;
  if (at_edge) {
    std::ostringstream w;
    w << "the dust reaches the source grid's inner edge (radfield.rho_min_rin = "
      << config.radfield.rho_min_rin << "): the grid, not sublimation, bounds it there; "
      << "lower radfield.rho_min_rin";
    warning = w.str();
  } else if (cell > 4.0 * finest) {
    std::ostringstream w;
    w << "the dust's innermost front at " << front / rin << " R_in lies in a source cell of "
      << cell << " R_in, " << cell / finest << " times the finest; its energy balance may "
      << "suffer: set radfield.rho_focus_rin = " << front / rin << " to put the fine cells there";
    warning = w.str();
  }
  return out.str();
}

std::string iterationReport(const rt::SublimationRimResult& rim, double rin) {
  std::ostringstream out;
  out << "sublimation: " << rim.steps.size() << " iterations, "
      << (rim.converged ? "converged" : "NOT converged") << "; per iteration front move, max|dW|, alpha, "
      << "midplane tau_r = 1 radius [R_in], Lambda-iterations, seconds (c: coarse directions):";
  for (const rt::SublimationStep& s : rim.steps)
    out << (s.phase == 0 ? " c(" : " (") << s.front_move << ", " << s.max_change << ", " << s.relaxation << ", " << s.rim_radius / rin << ", "
        << s.inner_iterations << ", " << s.seconds << ")";
  out << "\n";
  return out.str();
}

/// The solve's report: species, iteration, energy, rim and timings.
std::string mixtureSummary(const rt::MixtureRTResult& f, const rt::BandRTSettings& bs,
                           const std::vector<RadfieldSpecies>& list,
                           const std::vector<rt::MixtureSpecies>& species, const Config& config,
                           const std::vector<double>& step) {
  const RadfieldConfig& rf = config.radfield;
  std::ostringstream out;
  out << f.coef.front().nBands() << " bands, scattering " << rf.scattering << ", rim " << rf.rim
      << (rf.rim == "sublimation" ? ", reservoir " + rf.reservoir : std::string()) << "; "
      << list.size() << " species (abundance basis " << rf.abundance_basis << "):";
  for (std::size_t s = 0; s < list.size(); ++s)
    out << " " << list[s].label << " a = " << list[s].radius_um << " um of "
        << std::filesystem::path(list[s].optical_constants).filename().string()
        << ", abundance " << list[s].abundance << ", <Q_ext>* = " << species[s].optics.q_ext_star
        << ", tau share " << species[s].tau_share << ";";
  out << "\nsource grid " << bs.grid.rho_nodes.size() << " x " << bs.grid.s_nodes.size() << " ("
      << f.converge_nodes << " nodes with tau_r <= " << bs.grid.tau_converge << "); output grid "
      << bs.grid.out_r.size() << " x " << bs.grid.out_theta.size() << "\n"
      << "iteration (" << rf.acceleration << "): " << f.iteration.iterations << " iterations, "
      << f.iteration.ng_steps << " Ng steps, "
      << (f.iteration.converged ? "converged" : "NOT converged")
      << ", residual max|dT/T| = " << f.iteration.residual << "\n"
      << "energy: stellar luminosity extincted " << f.energy.extincted
      << " L*, diffuse luminosity through a sphere enclosing the dust " << f.energy.escaped
      << " L*, balance error " << 100.0 * f.energy.relativeError() << " %\n"
      << rimReport(f, bs.grid, list, config, step);
  return out.str();
}

/// The field in the import format with the species' temperatures and dust.
RadiationFieldTable mixtureTable(const rt::MixtureRTResult& f,
                                 const std::vector<rt::MixtureSpecies>& species,
                                 const std::vector<RadfieldSpecies>& list, const Config& config) {
  const double rin = config.disc.r_in_rstar, t_star = config.star.temperature_k;
  const double kappa_d1 = config.disc.tau_coefficient / rin;  // κ_ref at D = 1 [1/R*]
  RadiationFieldTable t;
  for (double r : f.r) t.r.push_back(r / rin);
  t.theta = f.theta;
  t.f_r = f.f_r;
  t.f_theta = f.f_theta;
  t.tau = f.tau;
  const std::size_t nout = f.f_r.size(), nb = species.front().optics.nBands();
  for (std::size_t k = 0; k < nout; ++k) t.temperature_k.push_back(f.temperature_ratio[k] * t_star);
  t.band_edges_um = species.front().optics.edges_um;
  t.f_r_diff_band = f.f_r_diff_band;
  t.f_theta_diff_band = f.f_theta_diff_band;
  // The mixture's relative band extinction where every species is present (τ_b = τ q_b).
  double x_sum = 0.0;
  for (const rt::MixtureSpecies& sp : species) x_sum += sp.tau_share;
  for (std::size_t b = 0; b < nb; ++b) {
    double q = 0.0;
    for (std::size_t s = 0; s < species.size(); ++s) q += species[s].tau_share * f.coef[s].ext[b];
    t.medium_q_ext_band.push_back(q / x_sum);
  }
  t.medium_q_ext_star = 1.0;
  t.star_temperature_k = t_star;
  for (std::size_t s = 0; s < species.size(); ++s) {
    t.species_label.push_back(list[s].label);
    t.species_radius_um.push_back(list[s].radius_um);
    t.species_tau_share.push_back(species[s].tau_share);
    for (std::size_t k = 0; k < nout; ++k) {
      t.species_temperature_k.push_back(f.temperature_ratio[s * nout + k] * t_star);
      t.species_dust.push_back(f.weight[s * nout + k] * f.reference_opacity[k] / kappa_d1);
      t.species_presence.push_back(f.weight[s * nout + k]);
    }
  }
  return t;
}

void describeMixture(const Config& config, RadiationFieldTable& t) {
  const RadfieldConfig& rf = config.radfield;
  t.attributes["title"] = "dustflow radfield: multi-band radiation pressure field of a grain mixture";
  t.attributes["method"] =
      "multi-band radiative equilibrium of a grain mixture (each species its own temperature), "
      "Planck point-source star, Mie opacities, scattering " + rf.scattering + ", rim " + rf.rim +
      (rf.rim == "sublimation" ? " (reservoir " + rf.reservoir + ")" : std::string()) +
      " (docs/model.md sec. 7.2): f = exp(-tau_r) r-hat + sum_b F_diff,b r^2/pi; temperature is "
      "that of the first species";
  t.attributes["medium"] = "mixture";
  t.attributes["scattering"] = rf.scattering;
}

}  // namespace

MixtureField solveMixtureField(const CommandOptions& opt, const Config& config,
                               const HerbigAeDisc& disc, const rt::StageProgress& progress) {
  const RadfieldConfig& rf = config.radfield;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<RadfieldSpecies> list = mixtureSpecies(rf);
  const std::vector<rt::MixtureSpecies> species = speciesOptics(config, list);
  rt::BandRTSettings bs;
  bs.grid = rt::radfieldSettings(rf, config.disc.r_in_rstar, opt.threads);
  bs.scattering = rt::parseScattering(rf.scattering);
  bs.energy_n_mu = rf.energy_n_mu;
  bs.energy_n_phi = rf.energy_n_phi;
  const bool unbounded = rf.rim == "sublimation" && rf.reservoir == "unbounded";
  const rt::GreyMedium reference = rt::herbigAeMedium(disc, rf, !unbounded);
  MixtureField out;
  std::string history;
  rt::MixtureRTResult f;
  if (rf.rim == "sublimation") {
    const double rho_d1_g_cm3 = 1e-3 * gasDensityAtD1_kg_m3(config);  // [g cm⁻³]
    rt::SublimationSettings sub{rf.sublimation_width, rf.sublimation_tolerance,
                                rf.sublimation_relaxation, rf.sublimation_max_iterations,
                                rf.sublimation_coarse_n_mu, rf.sublimation_coarse_n_phi, {}};
    const double rin = config.disc.r_in_rstar;
    if (!opt.quiet)
      sub.on_step = [rin, k = 0](const rt::SublimationStep& s) mutable noexcept {
        std::fprintf(stderr,
                     "radfield: sublimation iteration %d%s: front move %.3g, max|dW| %.3g, "
                     "alpha %.3g, midplane tau_r = 1 at %.5g R_in, %.1f s\n",
                     ++k, s.phase == 0 ? " (coarse directions)" : "", s.front_move,
                     s.max_change, s.relaxation, s.rim_radius / rin, s.seconds);
      };
    rt::SublimationRimResult rim = rt::solveSublimationRim(
        reference, species, sublimationLaws(list),
        [&disc, rho_d1_g_cm3](double rho, double z) { return rho_d1_g_cm3 * disc.gasDensity(rho, z); },
        bs, sub, progress);
    history = iterationReport(rim, config.disc.r_in_rstar);
    out.converged = rim.converged && rim.field.iteration.converged;
    f = std::move(rim.field);
  } else {
    const std::size_t n = bs.grid.rho_nodes.size() * bs.grid.s_nodes.size();
    f = rt::solveMixtureRadiativeTransfer(reference, species,
                                          std::vector<double>(species.size() * n, 1.0), bs,
                                          progress);
    out.converged = f.iteration.converged;
  }
  out.table = mixtureTable(f, species, list, config);
  describeMixture(config, out.table);
  std::ostringstream time;
  time << "time: total "
       << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s on "
       << bs.grid.threads << " thread(s)\n";
  std::vector<double> step;  // the reservoir's rim step at the source grid's ϱ nodes
  for (double rho : bs.grid.rho_nodes) step.push_back(unbounded ? 1.0 : disc.rimStep(rho));
  std::string warning;
  const std::string resolution = frontResolution(f, bs.grid, config, step, list.size(), warning);
  if (!warning.empty()) std::cerr << "dustflow: warning: " << warning << "\n";
  out.summary =
      mixtureSummary(f, bs, list, species, config, step) + resolution + history + time.str();
  return out;
}

}  // namespace dustflow
