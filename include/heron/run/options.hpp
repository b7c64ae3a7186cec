// What a run is asked to do, independent of where its results go: the
// model's choices (heron/case/model_options.hpp) and the worker threads.
// Every driver (heron run, heron sweep, the MPI driver) validates them here,
// once.
#pragma once

#include "heron/case/model_options.hpp"
#include "heron/levels/tone_correction.hpp"

namespace heron {

struct RunOptions : ModelOptions {
  int threads = 0;  // 0: all cores
  // Broadband self-noise summed directly at every observer of a snapshot
  // run, no far-field table (run/broadband.hpp; the tests' reference).
  bool broadband_direct = false;
  // A flyover's EPNL: the tone correction's start band (Annex 16 Vol I App 2
  // §4.3.1): 50 Hz for helicopters, 80 Hz for aeroplanes (--aeroplane).
  // Only a flyover computes EPNL (CheckAircraftOption).
  Aircraft aircraft = Aircraft::kHelicopter;

  // ModelOptions::Validate, and InputError for negative threads.
  void Validate() const;
};

}  // namespace heron
