// NORAH2 hemisphere (.hem). What NORAH2 assumes of a file, and so what this
// writes (EASA NORAH2 D1.5d Appendix A):
//  - levels are one-third octave band levels (dB re 20 uPa, unweighted) at
//    POLDIST = 60 m, on THETAOBSAC 0..180 deg x PHIOBSAC -90..90 deg in 10 deg
//    steps (the angles of AAM: theta 0 at the nose, phi 0 straight down,
//    positive to starboard, as HERON's source sphere);
//  - FREEFIELD = 2: free field, with the absorption from the centre to
//    POLDIST included, in the table's atmosphere TAMB/RELHUM/PAMB (ICAO
//    25 C, 70 %, 101325 Pa), which NORAH2 takes out again before it
//    propagates; so HERON's lossless sphere gets that absorption added here,
//    at each band's nominal centre (ISO 9613-1), which is what is taken out;
//  - NOVALUE = -999 marks a cell without a level.
// A band holds the energy sum of the blade-passage harmonics whose frequency
// lies between its base-10 edges (IEC 61260: f_m 10^(+-1/20)); a band with no
// harmonic in it, or none with a level, is NOVALUE. Harmonic phases do not
// survive banding (a band level is an energy), so the file has none.
// Written with CRLF line ends and tab separators, as the shipped files are.

#include "export/norah2_hemisphere_writer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "heron/base/error.hpp"
#include "heron/acoustics/propagation.hpp"
#include "heron/base/units.hpp"

namespace heron {
namespace {

constexpr double kPoleDistanceM = 60.0;  // POLDIST of every NORAH2 table
constexpr double kNoValue = -999.0;
constexpr int kAngles = 19;               // 0..180 and -90..90 in 10 deg steps
constexpr double kAngleStepDeg = 10.0;
// ICAO reference atmosphere of the tables (TAMB, RELHUM, PAMB).
constexpr Air kReferenceAir{298.15, 70.0, 101.325};

// The 31 nominal one-third octave centres, 10 Hz .. 10 kHz (IEC 61260).
constexpr std::array<double, 31> kNominalCentresHz = {
    10.0,   12.5,   16.0,   20.0,   25.0,   31.5,   40.0,   50.0,   63.0,   80.0,   100.0,
    125.0,  160.0,  200.0,  250.0,  315.0,  400.0,  500.0,  630.0,  800.0,  1000.0, 1250.0,
    1600.0, 2000.0, 2500.0, 3150.0, 4000.0, 5000.0, 6300.0, 8000.0, 10000.0};
constexpr int kFirstBandIndex = -20;  // exact centre 1000 * 10^(n / 10), n = -20..10

// The index of the band whose base-10 edges hold f, or -1 outside 10 Hz .. 10 kHz.
int BandOf(double frequency_hz) {
  const int n = static_cast<int>(std::lround(10.0 * std::log10(frequency_hz / 1000.0)));
  const int band = n - kFirstBandIndex;
  if (band < 0 || band >= static_cast<int>(kNominalCentresHz.size())) return -1;
  return band;
}

std::size_t IndexOf(const std::vector<double>& axis, double value_deg, const std::string& name) {
  for (std::size_t i = 0; i < axis.size(); ++i)
    if (std::abs(axis[i] - value_deg) < 1e-9) return i;
  ThrowInputError("--norah2-sphere", name,
                  "a source sphere whose theta holds 0, 10, .. 180 deg and whose phi holds -90, -80, .. 90 deg "
                  "(NORAH2's grid; e.g. theta = [0.0, 180.0, 5.0], phi = [-90.0, 90.0, 5.0])",
                  "no direction at " + FormatNumber(value_deg) + " deg");
}

// Text NORAH2 (a Windows program reading Latin-1) takes on one line.
std::string OneLine(const std::string& text) {
  std::string out;
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    out += (u < 0x20 || u >= 0x7f) ? ' ' : c;
  }
  return out;
}

std::string Number(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

void WriteNorah2Hemisphere(const std::string& path, const std::string& target, const SourceSphereField& sphere) {
  const std::size_t nt = sphere.theta_deg.size(), nk = sphere.frequency_hz.size();
  std::array<std::size_t, kAngles> theta_index{}, phi_index{};
  for (int i = 0; i < kAngles; ++i) {
    theta_index[i] = IndexOf(sphere.theta_deg, i * kAngleStepDeg, "theta");
    phi_index[i] = IndexOf(sphere.phi_deg, -90.0 + i * kAngleStepDeg, "phi");
  }
  std::vector<int> band(nk);
  for (std::size_t k = 0; k < nk; ++k) band[k] = BandOf(sphere.frequency_hz[k]);
  // From the reference radius to POLDIST by spherical spreading, plus the
  // reference absorption over POLDIST at each nominal centre.
  const double spreading_db = 20.0 * std::log10(sphere.reference_radius_m / kPoleDistanceM);
  std::array<double, kNominalCentresHz.size()> offset_db{};
  for (std::size_t b = 0; b < offset_db.size(); ++b)
    offset_db[b] = spreading_db - AbsorptionDbPerM(kNominalCentresHz[b], kReferenceAir) * kPoleDistanceM;

  struct Constant {
    const char* name;
    std::string value;
    const char* comment;
  };
  const Constant constants[] = {
      {"POLDIST", "60", "Distance at which hemisphere is defined, m"},
      {"FREEFIELD", "2", "Atmospheric absorption included in hemisphere"},
      {"NOVALUE", "-999", "no value indicator"},
      {"TAMB", "298.15", "Ambient temperature, deg Kelvin"},
      {"RELHUM", "70", "Relative humidity, %"},
      {"PAMB", "101325", "Ambient pressure, Pa"},
      // A prediction has no measurement: the reference atmosphere.
      {"Tm", "25", "Measurement ambient temperature at 10m, deg Celsius"},
      {"RHm", "70", "Measurement relative humidity at 10m, %"},
      {"Pm", "101325", "Measurement ambient pressure at 10m, Pa"},
      {"RmOmega", "100", "RotorRPM, % of the case's rotor speed"},
      // Still air: the hub's speed is its airspeed and its ground speed.
      {"ACSPEED", Number("%.6g", sphere.speed_m_s / kMetrePerSecondPerKnot), "Indicated airspeed, kts"},
      {"GAMM", Number("%.6g", sphere.flight_path_angle_deg), "Path angle, deg"},
      {"TW", "0", "Total wind, kts"},
      {"CW", "0", "Cross wind, kts"},
  };

  std::string out;
  const auto line = [&out](const std::string& text) { out += text + "\r\n"; };
  line(OneLine(sphere.title) + "\theron /" + OneLine(sphere.set) + " " + OneLine(sphere.source) + "\t");
  line(std::to_string(std::size(constants)) + "\t! # Table constants");
  for (const Constant& c : constants) line(std::string(c.name) + "\t" + c.value + "\t! " + c.comment);
  line("2\t! axes");
  std::string theta_row = "\t", phi_row = "\t", band_row = "\t";
  for (int i = 0; i < kAngles; ++i) {
    theta_row += Number("%g", i * kAngleStepDeg) + "\t";
    phi_row += Number("%g", -90.0 + i * kAngleStepDeg) + "\t";
  }
  for (double f : kNominalCentresHz) band_row += Number("%6.1f", f) + "\t";
  line("THETAOBSAC\t" + std::to_string(kAngles) + "\t0\t3\t0");
  line(theta_row);
  line("PHIOBSAC\t" + std::to_string(kAngles) + "\t0\t3\t0");
  line(phi_row);
  line("0\t! NPARAD: Additional point dependent parameters");
  line("NFREQ\t" + std::to_string(kNominalCentresHz.size()));
  line(band_row);
  for (int ip = 0; ip < kAngles; ++ip) {
    line("PHIOBSAC= " + Number("%.6f", -90.0 + ip * kAngleStepDeg));
    for (int it = 0; it < kAngles; ++it) {
      const std::size_t cell = (phi_index[ip] * nt + theta_index[it]) * nk;
      std::array<double, kNominalCentresHz.size()> energy{};
      energy.fill(-1.0);  // no harmonic with a level in the band
      for (std::size_t k = 0; k < nk; ++k) {
        const double level = sphere.level_db[cell + k];
        if (band[k] < 0 || !std::isfinite(level)) continue;
        energy[band[k]] = std::max(energy[band[k]], 0.0) + std::pow(10.0, level / 10.0);
      }
      std::string row = Number("%g", it * kAngleStepDeg);
      for (std::size_t b = 0; b < energy.size(); ++b) {
        const double level = energy[b] > 0.0 ? 10.0 * std::log10(energy[b]) + offset_db[b] : kNoValue;
        row += "\t" + Number("%.1f", level);
      }
      line(row);
    }
  }
  std::ofstream file(path, std::ios::binary);
  file << out;
  file.close();
  if (!file) throw std::runtime_error("cannot write " + target);
}

}  // namespace heron
