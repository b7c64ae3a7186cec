#pragma once

#include <cstddef>
#include <vector>

#include "acoustics/evaluator.hpp"
#include "heron/acoustics/evaluate.hpp"

namespace heron {

// Throws the first kernel diagnostic (lowest observer, then rotor) of a
// block of J observers as an InputError, naming the observer with `name_of`;
// outcomes are [j * rotors + h].
void CheckDiagnostics(const Case& rc, const std::vector<ObserverOutcome>& outcomes, std::size_t J,
                      const ObserverNamer& name_of);

}  // namespace heron
