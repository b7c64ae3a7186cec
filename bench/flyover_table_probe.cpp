// What the broadband far-field tables cost a flyover map's levels: runs a
// flyover case twice, the tables as every run reads them and the direct
// prepared sum at every hub-relative point (FlyoverOptions::broadband_direct),
// and prints, per band of the closest approach's elevation angle (from each
// receiver to the nearest point of the waypoints' polyline), the largest
// and the median |table - direct| of SEL_A, LASmax and EPNL:
//   flyover_table_probe CASE.toml [harmonics [threads]]     (default 10 2)
// A measurement for docs/BROADBAND.md, not a test: its tolerances live in
// tests/physics/flyover_broadband_test.cpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "heron/base/error.hpp"
#include "heron/case/case.hpp"
#include "heron/flyover/flyover.hpp"
#include "heron/loads/case_loads.hpp"

namespace {

using heron::Exposure;
using heron::Vec3;

class Keep final : public heron::ExposureSink {
 public:
  void WriteBlock(const heron::ExposureBlock& block) override {
    exposures.insert(exposures.end(), block.exposures.begin(), block.exposures.end());
    positions.insert(positions.end(), block.positions.begin(), block.positions.end());
  }
  void Finish(const heron::ConvergenceSummary&) override {}
  std::vector<Exposure> exposures;
  std::vector<Vec3> positions;
};

Keep Fly(const heron::Case& rc, int harmonics, int threads, bool direct) {
  heron::RunOptions options;
  options.threads = threads;
  options.harmonics = harmonics;
  Keep keep;
  heron::ExposureSink* sinks[] = {&keep};
  heron::FlyoverSummary summary;
  heron::FlyoverOptions flyover;
  flyover.broadband_direct = direct;
  heron::RunFlyover(rc, options, sinks, &summary, {}, flyover);
  return keep;
}

// The elevation of the path above the receiver's horizon at its closest
// approach: the angle from the receiver to the nearest point of the
// waypoints' polyline.
double ClosestElevationDeg(const std::vector<Vec3>& path, const Vec3& x) {
  double best = 1e300, elevation = 90.0;
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    Vec3 d{}, a{};
    double dd = 0.0, t = 0.0;
    for (int c = 0; c < 3; ++c) {
      d[c] = path[k + 1][c] - path[k][c];
      a[c] = x[c] - path[k][c];
      dd += d[c] * d[c];
      t += a[c] * d[c];
    }
    t = dd > 0.0 ? std::clamp(t / dd, 0.0, 1.0) : 0.0;
    double r2 = 0.0, h = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double p = path[k][c] + t * d[c] - x[c];
      r2 += p * p;
      if (c == 2) h = p;
    }
    if (r2 < best) {
      best = r2;
      elevation = std::asin(std::clamp(h / std::sqrt(r2), -1.0, 1.0)) * 180.0 / 3.14159265358979323846;
    }
  }
  return elevation;
}

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: flyover_table_probe CASE.toml [harmonics [threads]]\n");
    return 2;
  }
  const int harmonics = argc > 2 ? std::atoi(argv[2]) : 10;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 2;
  heron::Case rc;
  try {
    rc = heron::LoadCase(argv[1]);
  } catch (const heron::InputError& e) {
    std::fprintf(stderr, "flyover_table_probe: %s\n", e.what());
    return 2;
  }
  if (!rc.flight) {
    std::fprintf(stderr, "flyover_table_probe: %s has no [flight]\n", argv[1]);
    return 2;
  }
  Keep table, direct;
  try {
    table = Fly(rc, harmonics, threads, false);
    direct = Fly(rc, harmonics, threads, true);
  } catch (const heron::InputError& e) {
    std::fprintf(stderr, "flyover_table_probe: %s\n", e.what());
    return 2;
  }
  std::vector<Vec3> path;
  for (const auto& leg : rc.flight->Legs()) {
    if (path.empty()) path.push_back(leg.start);
    path.push_back(leg.end);
  }
  // Elevation bands (deg) of the closest approach.
  const std::array<double, 7> edges = {-90.0, 3.0, 6.0, 10.0, 20.0, 45.0, 90.01};
  std::printf("elevation_deg,receivers,sel_a_max_db,sel_a_median_db,lasmax_max_db,lasmax_median_db,epnl_max_db,"
              "epnl_median_db\n");
  for (std::size_t b = 0; b + 1 < edges.size(); ++b) {
    std::vector<double> sel, las, epnl;
    for (std::size_t j = 0; j < table.exposures.size(); ++j) {
      const double e = ClosestElevationDeg(path, table.positions[j]);
      if (e < edges[b] || e >= edges[b + 1]) continue;
      const Exposure &t = table.exposures[j], &d = direct.exposures[j];
      sel.push_back(std::abs(t.sel_a_db - d.sel_a_db));
      las.push_back(std::abs(t.lasmax_db - d.lasmax_db));
      if (std::isfinite(t.epnl_db) && std::isfinite(d.epnl_db)) epnl.push_back(std::abs(t.epnl_db - d.epnl_db));
    }
    if (sel.empty()) continue;
    const auto max = [](const std::vector<double>& v) { return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end()); };
    std::printf("%g..%g,%zu,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n", edges[b], std::min(edges[b + 1], 90.0), sel.size(),
                max(sel), Median(sel), max(las), Median(las), max(epnl), Median(epnl));
  }
  return 0;
}
