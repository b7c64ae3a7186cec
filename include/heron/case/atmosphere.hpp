// The air and the ground of a case, as data: the state of the air that the
// speed of sound and absorption depend on, the ground plane that reflects,
// and the named ground surfaces a case may give instead of a flow
// resistivity. The physics applied to them is in heron/acoustics/
// (propagation.hpp, reflection.hpp).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace heron {

// The state of the air that absorption depends on.
struct Air {
  double temperature_k = 288.15;         // K
  double relative_humidity_pct = 70.0;   // %, 0..100
  double pressure_kpa = 101.325;         // kPa
};

// The empirical model that gives an impedance ground's admittance from its
// flow resistivity ([ground] impedance_model; heron/acoustics/reflection.hpp).
enum class ImpedanceModel { kDelanyBazley, kMiki };

// The model's name in a case file ("delany_bazley", "miki") and as the
// outputs describe it ("Delany-Bazley", "Miki").
std::string_view ImpedanceModelKey(ImpedanceModel model);
std::string_view ImpedanceModelName(ImpedanceModel model);

// A ground plane Z = height (fixed axes) that reflects the sound: rigid
// (reflection coefficient 1) or, with a flow resistivity, an impedance
// ground (Delany-Bazley or Miki, Chien-Soroka: heron/acoustics/reflection.hpp).
struct Ground {
  double height = 0.0;                   // m
  double flow_resistivity_kpa_s_m2 = 0;  // 0: rigid
  ImpedanceModel impedance_model = ImpedanceModel::kDelanyBazley;
  bool rigid() const { return flow_resistivity_kpa_s_m2 == 0; }
};

// A named ground surface and the flow resistivity that stands for it: a
// representative value inside the range footprint tools tabulate for that
// kind of ground (Embleton, Piercy and Daigle 1983; Attenborough 1985).
struct NamedSurface {
  std::string_view name;
  double flow_resistivity_kpa_s_m2;
};

// Every named surface, in order of growing flow resistivity.
std::span<const NamedSurface> NamedSurfaces();

// The flow resistivity (kPa s/m^2) of a named surface, or none if the name is unknown.
std::optional<double> SurfaceFlowResistivity(std::string_view name);

inline constexpr double kZeroCelsiusK = 273.15;

// The speed of sound in air at T (K): 343.2 sqrt(T / 293.15 K) m/s
// (ISO 9613-1:1993, eq. A.5 with its reference temperature).
double SpeedOfSoundInAir(double temperature_k);

}  // namespace heron
