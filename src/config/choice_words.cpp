// The words of the configuration's enumerations (include/dustflow/config/choice_words.h).
#include "dustflow/config/choice_words.h"

namespace dustflow {

const ChoiceWords<DiscModel>& discModelWords() {
  static const ChoiceWords<DiscModel> w = {{"herbig_ae", DiscModel::HerbigAe},
                                           {"uniform", DiscModel::Uniform},
                                           {"vertical_oscillator", DiscModel::VerticalOscillator},
                                           {"stratified_epstein", DiscModel::StratifiedEpstein},
                                           {"sub_keplerian", DiscModel::SubKeplerian},
                                           {"mhd_wind", DiscModel::MhdWind}};
  return w;
}

const ChoiceWords<AnalyticGravity>& analyticGravityWords() {
  static const ChoiceWords<AnalyticGravity> w = {{"default", AnalyticGravity::Default},
                                                 {"point_mass", AnalyticGravity::PointMass},
                                                 {"none", AnalyticGravity::None},
                                                 {"vertical", AnalyticGravity::Vertical}};
  return w;
}

const ChoiceWords<TauSource>& tauSourceWords() {
  static const ChoiceWords<TauSource> w = {{"analytic", TauSource::Analytic},
                                           {"field", TauSource::Field}};
  return w;
}

const ChoiceWords<AnalyticTauModel>& analyticTauModelWords() {
  static const ChoiceWords<AnalyticTauModel> w = {{"none", AnalyticTauModel::None},
                                                  {"gaussian_z", AnalyticTauModel::GaussianZ},
                                                  {"linear_rho", AnalyticTauModel::LinearRho}};
  return w;
}

const ChoiceWords<RadiationMode>& radiationModeWords() {
  static const ChoiceWords<RadiationMode> w = {{"off", RadiationMode::Off},
                                               {"radial", RadiationMode::Radial},
                                               {"field", RadiationMode::Field},
                                               {"ttau_field", RadiationMode::TTauField}};
  return w;
}

const ChoiceWords<MethodChoice>& methodWords() {
  static const ChoiceWords<MethodChoice> w = {{"auto", MethodChoice::Auto},
                                              {"adams", MethodChoice::Adams},
                                              {"bdf", MethodChoice::Bdf},
                                              {"ark-imex", MethodChoice::ArkImex},
                                              {"dirk", MethodChoice::Dirk}};
  return w;
}

const ChoiceWords<LinearSolverChoice>& linearSolverWords() {
  static const ChoiceWords<LinearSolverChoice> w = {{"dense", LinearSolverChoice::Dense},
                                                    {"klu-batch", LinearSolverChoice::KluBatch}};
  return w;
}

const ChoiceWords<InitialVelocity>& initialVelocityWords() {
  static const ChoiceWords<InitialVelocity> w = {{"gas", InitialVelocity::Gas},
                                                 {"steady", InitialVelocity::Steady},
                                                 {"keplerian", InitialVelocity::Keplerian}};
  return w;
}

}  // namespace dustflow
