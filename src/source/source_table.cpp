#include "heron/source/source_table.hpp"

#include <algorithm>

#include "heron/base/units.hpp"
#include "base/parallel_for.hpp"

namespace heron {

bool IsPeriodic(const Rotor& rotor) { return rotor.theta_dot == 0.0 && rotor.phi_dot == 0.0; }

int HighestInputHarmonic(const Rotor& rotor) {
  int k = std::max(rotor.beta.NumHarmonics(), rotor.zeta.NumHarmonics());
  for (const BladeStation& s : rotor.stations) {
    k = std::max({k, s.eta_N.NumHarmonics(), s.eta_T.NumHarmonics(), s.F_N.NumHarmonics(),
                  s.F_T.NumHarmonics()});
  }
  return k;
}

SourceTable BuildSourceTable(const Rotor& rotor, int samples_per_revolution, Geometry geometry, int stride,
                             bool jerk) {
  const std::vector<StationModel> models = BuildStationModels(rotor);
  SourceTable t;
  t.num_stations = static_cast<int>(models.size());
  t.num_samples = samples_per_revolution / stride;
  // tau of sample j: (j stride) times the full table's step, as in it.
  const double dtau = 2.0 * kPi / (rotor.omega * samples_per_revolution);
  t.dtau = dtau * stride;
  const std::size_t size = static_cast<std::size_t>(t.num_stations) * t.num_samples;
  for (auto* column : {&t.yx, &t.yy, &t.yz, &t.vx, &t.vy, &t.vz, &t.ax, &t.ay, &t.az, &t.lx,
                       &t.ly, &t.lz, &t.ldx, &t.ldy, &t.ldz}) {
    column->resize(size);
  }
  if (jerk) {
    for (auto* column : {&t.jx, &t.jy, &t.jz}) column->resize(size);
  }
  // Every entry is computed alone from read-only data, so the table is the
  // same bit for bit on any number of threads; in parallel because Phase I is
  // otherwise the serial part of a run (it would cap the 2-thread speed-up).
  auto fill = [&](const IndexRange& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      const int n = static_cast<int>(i / t.num_samples), j = static_cast<int>(i % t.num_samples);
      const double tau = (j * stride) * dtau;
      const SourceState s = EvaluateExactSource(rotor, models[n], rotor.psi0, tau, geometry);
      t.yx[i] = s.y[0] - (rotor.hub_position[0] + rotor.hub_velocity[0] * tau);
      t.yy[i] = s.y[1] - (rotor.hub_position[1] + rotor.hub_velocity[1] * tau);
      t.yz[i] = s.y[2] - (rotor.hub_position[2] + rotor.hub_velocity[2] * tau);
      t.vx[i] = s.v[0]; t.vy[i] = s.v[1]; t.vz[i] = s.v[2];
      t.ax[i] = s.a[0]; t.ay[i] = s.a[1]; t.az[i] = s.a[2];
      if (jerk) { t.jx[i] = s.j[0]; t.jy[i] = s.j[1]; t.jz[i] = s.j[2]; }
      t.lx[i] = s.l[0]; t.ly[i] = s.l[1]; t.lz[i] = s.l[2];
      t.ldx[i] = s.ldot[0]; t.ldy[i] = s.ldot[1]; t.ldz[i] = s.ldot[2];
    }
  };
  ParallelFor(size, 256, fill);
  return t;
}

SourceTable Subsample(const SourceTable& table, int stride) {
  SourceTable t;
  t.num_stations = table.num_stations;
  t.num_samples = table.num_samples / stride;
  t.dtau = table.dtau * stride;
  std::vector<double> SourceTable::*const columns[] = {
      &SourceTable::yx, &SourceTable::yy, &SourceTable::yz, &SourceTable::vx, &SourceTable::vy,
      &SourceTable::vz, &SourceTable::ax, &SourceTable::ay, &SourceTable::az, &SourceTable::lx,
      &SourceTable::ly, &SourceTable::lz, &SourceTable::ldx, &SourceTable::ldy, &SourceTable::ldz,
      &SourceTable::jx, &SourceTable::jy, &SourceTable::jz};
  for (auto column : columns) {
    const std::vector<double>& from = table.*column;
    std::vector<double>& to = t.*column;
    if (from.empty()) continue;  // the jerk of a table without it
    to.resize(static_cast<std::size_t>(t.num_stations) * t.num_samples);
    for (int n = 0; n < t.num_stations; ++n) {
      for (int j = 0; j < t.num_samples; ++j) {
        to[static_cast<std::size_t>(n) * t.num_samples + j] =
            from[static_cast<std::size_t>(n) * table.num_samples + static_cast<std::size_t>(j) * stride];
      }
    }
  }
  return t;
}

}  // namespace heron
