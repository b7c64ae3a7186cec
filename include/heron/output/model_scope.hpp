// What a run's results are, in words: the observers' frame, the noise terms,
// the harmonics and the propagation. One description, derived from what the
// run actually did, written to the HDF5 root attributes and drawn on the plot
// (tools/plot_footprint.py reads the attributes), so that a map is never
// taken for more than it is.
#pragma once

#include <string>

#include "heron/case/case.hpp"
#include "heron/case/model_options.hpp"

namespace heron {

struct ModelScope {
  // "moving with the hub": each observer moves with rotor 1's hub at its
  // nominal position (docs/EQUATIONS.md), so a grid is the field around the
  // helicopter at one instant, not the exposure of fixed ground points;
  // "fixed on the ground" for a flyover run ([flight]).
  std::string observer_frame;
  std::string noise_terms;  // "loading": the rotating blade forces (compact F1A dipole)
  std::string harmonics;    // "1..10": the blade-passage harmonics computed
  std::string propagation;  // "free field", or DescribePropagation's text
  // One sentence of all four, for plots: "observers moving with the hub ...".
  std::string Summary() const;
};

// `highest_harmonic`: the largest number of harmonics any source has (K in
// exact mode, the largest KMAX in heron1 mode).
ModelScope DescribeModelScope(const Case& rotor_case, const ModelOptions& options, int highest_harmonic);

}  // namespace heron
