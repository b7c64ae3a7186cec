// The broadband stage of a snapshot run: each blade rotor's prepared
// self-noise (heron/acoustics/rotor_broadband.hpp) once per run, and where
// the run has enough observers its far-field table
// (heron/acoustics/broadband_far_field.hpp, as a flyover's), then per block
// of observers the received band mean squares the levels add in.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "heron/acoustics/broadband_far_field.hpp"
#include "heron/acoustics/rotor_broadband.hpp"
#include "heron/case/case.hpp"
#include "heron/levels/levels.hpp"
#include "heron/run/options.hpp"

namespace heron {

struct BroadbandStage {
  std::vector<std::optional<RotorBroadband>> rotors;  // per rotor; none without a blade
  std::vector<BroadbandPropagation> paths;            // per rotor with a table: the air and ground (none: free field)
  // Per rotor with a table, where asked (PrepareBroadbandFarFields): its
  // far-field table, pointing into `rotors` (the stage is not copied after).
  std::vector<std::optional<BroadbandFarField>> far;
};

// RotorSelfNoiseOptions of a blade rotor's keys ([rotor.blade]).
RotorSelfNoiseOptions SelfNoiseOptions(const RotorBlade& blade);

// The stage for the case's blade rotors (their loads found), or none when
// the run's terms have no broadband (ResolveTerms).
std::optional<BroadbandStage> PrepareBroadband(const Case& rc, const RunOptions& options);

// Every rotor's far-field table with `options` (a flyover's legs).
void PrepareBroadbandFarFields(BroadbandStage& stage, const BroadbandFarFieldOptions& options);

// A snapshot run's tables: per rotor, only where the run's observers (every
// set's) that the table would read (BroadbandFarFieldReads) outnumber its
// cost in direct sums (BroadbandFarFieldCost: about 703 for the H-34 of 4
// blades, every observer below the hub), and not with RunOptions::broadband_direct;
// filled only at the nodes those observers read (FillBroadbandFarField). Each
// mechanism tabulated (the output's per-mechanism bands), the lower half of
// the directions where every observer is at or below the hub, a polar step
// of 1.25 degrees within 15 of the horizontal and 0.625 within 5, and the
// direct sum nearer than 11 R, within 3 degrees of the horizontal and,
// within 5, nearer than 20 R (tests/physics/broadband_far_field_test.cpp
// validates the table from 11 R out and more than 10 degrees from the
// horizontal, tests/physics/snapshot_broadband_test.cpp ground maps' down
// to 3).
void PrepareSnapshotFarFields(BroadbandStage& stage, const Case& rc, const std::vector<ObserverSet>& sets,
                              const RunOptions& options);

// The block's broadband at `positions` (from the rotor's far-field table
// where it has one and the observer is in it, else the direct sum), observers in parallel (each from
// read-only tables into its own slots: independent of the thread count).
void EvaluateBroadband(const BroadbandStage& stage, std::span<const Vec3> positions, BroadbandBlock& out);

}  // namespace heron
