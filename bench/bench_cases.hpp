// Cases for the benchmarks, built programmatically in SI from the
// repository's own H-34 deck (configs/h151.deck, found through
// HERON_SOURCE_DIR, which bench/CMakeLists.txt defines as the repository root).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "heron/input/deck_reader.hpp"
#include "heron/case/case.hpp"
#include "heron/base/units.hpp"

#ifndef HERON_SOURCE_DIR
#error "HERON_SOURCE_DIR (the repository root, a string literal) must be defined by the build"
#endif

namespace heron::bench {

// The H-34 case of the report (configs/h151.deck) with its two sample observers.
inline Case H34() { return ReadDeck(std::string(HERON_SOURCE_DIR) + "/configs/h151.deck"); }

// nx x ny ground observers (Z = 0) at `spacing_ft` centred under the hub's
// nominal position (X_H, Y_H), row-major (x fastest). The origin strings stay
// empty: errors then name the case file, and a 10^6 grid carries no strings.
inline void SetGroundGrid(Case& rc, int nx, int ny, double spacing_ft = 20.0) {
  const double h = spacing_ft * kMetrePerFoot;
  const Vec3& hub = rc.rotors[0].hub_position;
  rc.observers.clear();
  rc.observers.resize(static_cast<std::size_t>(nx) * ny);
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) {
      Observer& o = rc.observers[static_cast<std::size_t>(iy) * nx + ix];
      o.position = {hub[0] + (ix - 0.5 * (nx - 1)) * h, hub[1] + (iy - 0.5 * (ny - 1)) * h, 0.0};
    }
  }
}

// The first `count` observers of a 100 x 100 grid taken with a stride that
// spreads them over the whole grid (for the slow 1969 baseline).
inline void SetStridedGrid(Case& rc, int count) {
  Case full = rc;
  SetGroundGrid(full, 100, 100);
  rc.observers.clear();
  const std::size_t stride = full.observers.size() / static_cast<std::size_t>(count);
  for (int j = 0; j < count; ++j) rc.observers.push_back(full.observers[j * stride]);
}

// The H-34 rotor with `n` stations spread over the deck's span (r/R from
// 0.25 to 0.95), each carrying the loads and deflections of the nearest deck
// station, so the work per station stays that of the deck.
inline void SetStations(Rotor& rotor, int n) {
  const std::vector<BladeStation> deck = rotor.stations;
  rotor.stations.clear();
  for (int i = 0; i < n; ++i) {
    const double x = n == 1 ? 0.75 : 0.25 + 0.7 * i / (n - 1);
    std::size_t best = 0;
    for (std::size_t s = 1; s < deck.size(); ++s) {
      if (std::abs(deck[s].r_over_R - x) < std::abs(deck[best].r_over_R - x)) best = s;
    }
    BladeStation st = deck[best];
    st.r_over_R = x;
    rotor.stations.push_back(st);
  }
}

// The H-34 rotor with B blades; the thrust per blade scales as 4 / B so the
// rotor's thrust stays that of the deck. heron1's M = 9 B keeps M / B = 9.
inline void SetBlades(Rotor& rotor, int B) {
  const double scale = static_cast<double>(rotor.num_blades) / B;
  for (BladeStation& s : rotor.stations) {
    s.F_N = s.F_N.Scaled(scale);
    s.F_T = s.F_T.Scaled(scale);
  }
  rotor.num_blades = B;
  rotor.heron1.M = 9 * B;
}

}  // namespace heron::bench
