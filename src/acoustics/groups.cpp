#include "acoustics/groups.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace heron {

RotorSpectra MakeSpectra(const Rotor& rotor, int h, int K, std::size_t J) {
  RotorSpectra s;
  s.label = std::to_string(h + 1);
  s.members = {h};
  s.blade_passage_hz = rotor.BladePassageFrequencyHz();
  s.num_harmonics = K;
  s.frequency_hz.resize(J * K);
  s.p_cos_pa.resize(J * K);
  s.p_sin_pa.resize(J * K);
  s.retarded_hub.resize(J * 3);
  s.hub_mach.resize(J);
  s.floor_pa.resize(J);
  return s;
}

std::vector<RotorSpectra> CombineGroups(const Case& rc, const std::vector<RotorSpectra>& rotors,
                                        std::size_t J) {
  std::vector<RotorSpectra> groups;
  const int H = static_cast<int>(rotors.size());
  std::vector<bool> taken(H, false);
  for (int h = 0; h < H; ++h) {
    if (taken[h]) continue;
    std::vector<int> members = {h};
    for (int g = h + 1; g < H; ++g) {
      const double a = rotors[h].blade_passage_hz, b = rotors[g].blade_passage_hz;
      if (!taken[g] && std::abs(a - b) <= 1e-9 * std::max(a, b)) members.push_back(g);
    }
    if (members.size() < 2) continue;
    int K = rotors[h].num_harmonics;
    for (int g : members) { taken[g] = true; K = std::min(K, rotors[g].num_harmonics); }
    RotorSpectra sum = MakeSpectra(rc.rotors[h], h, K, J);
    sum.members = members;
    sum.label.clear();
    for (int g : members) {
      if (!sum.label.empty()) sum.label += '+';
      sum.label += std::to_string(g + 1);
    }
    const RotorSpectra& first = rotors[h];
    for (std::size_t j = 0; j < J; ++j) {
      // Members that cancel leave rounding of their own size: the group's
      // floor is the sum of theirs (heron/source/level_floor.hpp).
      double floor_pa = 0.0;
      for (int g : members) floor_pa += rotors[g].floor_pa[j];
      sum.floor_pa[j] = floor_pa;
      for (int k = 0; k < K; ++k) {
        double c = 0.0, s = 0.0;
        for (int g : members) {
          c += rotors[g].p_cos_pa[j * rotors[g].num_harmonics + k];
          s += rotors[g].p_sin_pa[j * rotors[g].num_harmonics + k];
        }
        if (std::hypot(c, s) < floor_pa) c = s = 0.0;
        sum.p_cos_pa[j * K + k] = c;
        sum.p_sin_pa[j * K + k] = s;
        sum.frequency_hz[j * K + k] = first.frequency_hz[j * first.num_harmonics + k];
      }
      for (int i = 0; i < 3; ++i) sum.retarded_hub[j * 3 + i] = first.retarded_hub[j * 3 + i];
      sum.hub_mach[j] = first.hub_mach[j];
    }
    groups.push_back(std::move(sum));
  }
  return groups;
}

}  // namespace heron
