#include "run/broadband.hpp"

#include <tbb/enumerable_thread_specific.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <limits>

#include "base/parallel_for.hpp"
#include "heron/levels/bands.hpp"
#include "heron/loads/trim.hpp"
#include "heron/source/phase_one.hpp"

namespace heron {

RotorSelfNoiseOptions SelfNoiseOptions(const RotorBlade& blade) {
  const BladeSelfNoise& k = blade.self_noise;
  RotorSelfNoiseOptions o;
  o.boundary_layer = {k.tripped ? BoundaryLayer::kTripped : BoundaryLayer::kUntripped};
  o.te_thickness = k.te_thickness;
  o.te_angle = k.te_angle;
  o.tip = k.tip_flat ? BladeTip::kFlat : BladeTip::kRounded;
  const std::array<bool, 6> on = k.Mechanisms();
  std::copy(on.begin(), on.end(), std::begin(o.mechanisms));
  return o;
}

std::optional<BroadbandStage> PrepareBroadband(const Case& rc, const RunOptions& options) {
  if (!ResolveTerms(rc, options).broadband) return std::nullopt;
  BroadbandStage stage;
  const std::optional<Air> air = options.free_field ? std::nullopt : rc.air;
  const std::optional<Ground> ground = options.free_field ? std::nullopt : rc.ground;
  std::vector<double> centres;
  for (int b = 0; b < kNumBands; ++b) centres.push_back(BandCentreHz(b));
  stage.rotors.resize(rc.rotors.size());
  stage.paths.resize(rc.rotors.size());
  for (std::size_t h = 0; h < rc.rotors.size(); ++h) {
    const Rotor& rotor = rc.rotors[h];
    if (!rotor.blade || !rotor.aerodynamics) continue;
    // The loads' viscosity: [atmosphere] kinematic_viscosity or Sutherland's law.
    const double nu = RotorFlightCondition(rc, rotor).kinematic_viscosity;
    stage.rotors[h] = PrepareRotorBroadband(rotor, *rotor.aerodynamics, rc.c0, nu, centres, SelfNoiseOptions(*rotor.blade));
    stage.paths[h] = PrepareBroadbandPropagation(*stage.rotors[h], air, ground);
  }
  return stage;
}

void PrepareBroadbandFarFields(BroadbandStage& stage, const BroadbandFarFieldOptions& options) {
  stage.far.assign(stage.rotors.size(), std::nullopt);
  for (std::size_t h = 0; h < stage.rotors.size(); ++h)
    if (stage.rotors[h]) stage.far[h] = PrepareBroadbandFarField(*stage.rotors[h], options);
}

void PrepareSnapshotFarFields(BroadbandStage& stage, const Case& rc, const std::vector<ObserverSet>& sets,
                              const RunOptions& options) {
  stage.far.assign(stage.rotors.size(), std::nullopt);
  if (options.broadband_direct) return;
  double highest = -std::numeric_limits<double>::infinity();
  for (const ObserverSet& set : sets)
    for (std::size_t j = 0; j < set.size(); ++j) highest = std::max(highest, set.Position(j)[2]);
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  for (std::size_t h = 0; h < stage.rotors.size(); ++h) {
    if (!stage.rotors[h]) continue;
    const RotorBroadband& t = *stage.rotors[h];
    const BroadbandPropagation& paths = stage.paths[h];
    BroadbandFarFieldOptions far;
    far.per_mechanism = true;
    far.near_radii = 11.0;
    // Nearer the horizontal than 3 degrees the table is not validated
    // (docs/BROADBAND.md, "In snapshot maps"); from there to 5 degrees its
    // polar step is the options' 0.625 degrees, as the flyovers', and to 15
    // degrees 1.25 (the flyovers' 2.5), the sum's narrow minimum about the
    // disk's plane being sharper than that resolves at a map's nearer
    // observers.
    far.plane_direct = 3.0 * kDeg;
    far.plane_step = 1.25 * kDeg;
    far.plane_fine_near_radii = 20.0;
    // The image observers are below the ground, lower still.
    far.polar_max = highest <= rc.rotors[h].hub_position[2] ? 90.0 * kDeg : 180.0 * kDeg;
    // The table pays where it would read more observers than it costs in
    // direct sums (each observer's emission geometry, twice over a ground,
    // is a small part of one sum).
    const double cost = BroadbandFarFieldCost(t, far);
    const double plane = paths.ground ? paths.ground->height : 0.0;
    double reads = 0.0;
    for (const ObserverSet& set : sets)
      for (std::size_t j = 0; j < set.size() && reads <= cost; ++j)
        if (BroadbandFarFieldReads(t, far, paths, set.Position(j), plane)) reads += 1.0;
    if (!(reads > cost)) continue;
    // Only the nodes the observers read: a ground map below the rotor reads
    // part of the directions (the values the same as a whole table's).
    far.on_demand = true;
    stage.far[h] = PrepareBroadbandFarField(t, far);
    constexpr std::size_t kBlock = 65536;  // observers a pass, so that memory does not grow with the map
    std::vector<Vec3> block;
    for (const ObserverSet& set : sets)
      for (std::size_t first = 0; first < set.size(); first += kBlock) {
        block.resize(std::min(kBlock, set.size() - first));
        for (std::size_t j = 0; j < block.size(); ++j) block[j] = set.Position(first + j);
        FillBroadbandFarField(*stage.far[h], paths, block, std::span<const double>(&plane, 1));
      }
  }
}

void EvaluateBroadband(const BroadbandStage& stage, std::span<const Vec3> positions, BroadbandBlock& out) {
  const std::size_t J = positions.size();
  const std::size_t per = static_cast<std::size_t>(kBroadbandMechanisms) * kNumBands;
  out.rotors.resize(stage.rotors.size());
  for (std::size_t h = 0; h < stage.rotors.size(); ++h) {
    std::vector<double>& bb = out.rotors[h];
    if (!stage.rotors[h]) {
      bb.clear();
      continue;
    }
    bb.resize(J * per);
    tbb::enumerable_thread_specific<RotorBroadbandScratch> scratches;
    const double plane = stage.paths[h].ground ? stage.paths[h].ground->height : 0.0;
    const BroadbandFarField* far = h < stage.far.size() && stage.far[h] ? &*stage.far[h] : nullptr;
    ParallelFor(J, 4, [&](const IndexRange& range) {
      RotorBroadbandScratch& w = scratches.local();
      for (std::size_t j = range.begin(); j != range.end(); ++j) {
        const std::span<double> out(bb.data() + j * per, per);
        if (far != nullptr)
          BroadbandFarFieldBands(*far, stage.paths[h], positions[j], plane, w, out);
        else
          ReceivedRotorBroadband(*stage.rotors[h], stage.paths[h], positions[j], plane, w, out);
      }
    });
  }
}

}  // namespace heron
