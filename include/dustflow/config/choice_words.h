#pragma once
// The word of each value of the configuration's enumerations, written once: the key tables
// (config_keys.cpp), the readers (config.cpp) and the effective-configuration dump
// (config_dump.cpp, toString) all read these tables.
#include <string>
#include <utility>
#include <vector>

#include "dustflow/config/config.h"

namespace dustflow {

template <typename E>
using ChoiceWords = std::vector<std::pair<std::string, E>>;

const ChoiceWords<DiscModel>& discModelWords();
const ChoiceWords<TauSource>& tauSourceWords();
const ChoiceWords<AnalyticGravity>& analyticGravityWords();
const ChoiceWords<AnalyticTauModel>& analyticTauModelWords();
const ChoiceWords<RadiationMode>& radiationModeWords();
const ChoiceWords<MethodChoice>& methodWords();
const ChoiceWords<LinearSolverChoice>& linearSolverWords();
const ChoiceWords<InitialVelocity>& initialVelocityWords();

/// The word of `v` in `words`, or "?" for a value the table lacks.
template <typename E>
const char* wordOf(const ChoiceWords<E>& words, E v) {
  for (const auto& [word, value] : words)
    if (value == v) return word.c_str();
  return "?";
}

}  // namespace dustflow
