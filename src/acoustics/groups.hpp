// Result arrays of one rotor, and the coherent groups of rotors.
#pragma once

#include <cstddef>
#include <vector>

#include "heron/acoustics/results.hpp"
#include "heron/case/case.hpp"

namespace heron {

// Spectra of rotor h (K harmonics) at J observers, sized but not zeroed
// (unzeroed_vector.hpp): the caller writes every element, as the evaluator
// does per observer and CombineGroups per group.
RotorSpectra MakeSpectra(const Rotor& rotor, int h, int K, std::size_t J);

// Rotors with one blade-passage frequency (relative 1e-9) add coherently: their
// observer-time windows coincide, so C and S add. One entry per group of two
// or more rotors.
std::vector<RotorSpectra> CombineGroups(const Case& rc, const std::vector<RotorSpectra>& rotors,
                                        std::size_t J);

}  // namespace heron
