#include "heron/case/atmosphere.hpp"

#include <cmath>

namespace heron {

namespace {
constexpr NamedSurface kSurfaces[] = {
    {"snow", 30.0},          {"forest_floor", 50.0}, {"grass", 200.0},     {"compacted_soil", 2000.0},
    {"dirt_road", 3000.0},   {"concrete", 2.0e4},    {"asphalt", 3.0e4},
};
}  // namespace

std::span<const NamedSurface> NamedSurfaces() { return kSurfaces; }

std::optional<double> SurfaceFlowResistivity(std::string_view name) {
  for (const NamedSurface& s : kSurfaces)
    if (s.name == name) return s.flow_resistivity_kpa_s_m2;
  return std::nullopt;
}

std::string_view ImpedanceModelKey(ImpedanceModel model) {
  return model == ImpedanceModel::kMiki ? "miki" : "delany_bazley";
}

std::string_view ImpedanceModelName(ImpedanceModel model) {
  return model == ImpedanceModel::kMiki ? "Miki" : "Delany-Bazley";
}

double SpeedOfSoundInAir(double temperature_k) { return 343.2 * std::sqrt(temperature_k / 293.15); }

}  // namespace heron
