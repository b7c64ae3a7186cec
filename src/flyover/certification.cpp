#include "heron/flyover/certification.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "heron/base/units.hpp"

namespace heron {

double CertificationLevel(std::span<const double, 3> epnl_db) {
  double sum = 0.0;
  for (double e : epnl_db) {
    if (!std::isfinite(e)) return -std::numeric_limits<double>::infinity();
    sum += e;
  }
  return sum / 3.0;  // an arithmetic mean of levels, not an energy mean
}

bool HasCertificationMicrophones(const Case& rotor_case) {
  const std::vector<ObserverSet> sets = RunSets(rotor_case);
  return std::any_of(sets.begin(), sets.end(), [](const ObserverSet& s) { return s.certification.has_value(); });
}

void CertificationSummarySink::WriteBlock(const ExposureBlock& block) {
  if (!block.set.certification) return;
  if (block.first == 0) sets_.push_back({block.set.name, *block.set.certification, {}, {}});
  CertificationMicrophones& m = sets_.back();
  for (std::size_t j = 0; j < block.positions.size(); ++j) {
    const std::size_t i = block.first + j;
    if (i >= 3) continue;
    m.positions[i] = block.positions[j];
    m.exposures[i] = block.exposures[j];
  }
}

std::string CertificationSummarySink::Report() const {
  std::string text;
  char line[256];
  const auto db = [](double v) {
    char s[32];
    if (std::isfinite(v)) std::snprintf(s, sizeof s, "%.2f", v);
    else std::snprintf(s, sizeof s, "-");
    return std::string(s);
  };
  for (const CertificationMicrophones& m : sets_) {
    std::snprintf(line, sizeof line,
                  "heron: certification set %s: reference point (%.1f, %.1f) m, %.1f m along the ground track "
                  "(heading %.1f deg), sidelines %.1f m, microphones %.2f m up%s\n",
                  m.set.c_str(), m.layout.reference_x, m.layout.reference_y, m.layout.along_track,
                  m.layout.heading / kRadPerDeg, m.layout.sideline, m.layout.height,
                  aircraft_ == Aircraft::kAeroplane ? "; tone correction from 80 Hz (--aeroplane)" : "");
    text += line;
    text += "heron:   microphone   x_m       y_m       EPNL (EPNdB)  PNLTM (TPNdB)  D (dB)  t_PNLTM (s)  clipped\n";
    std::array<double, 3> epnl{};
    bool clipped = false;
    for (std::size_t i = 0; i < 3; ++i) {
      const Exposure& e = m.exposures[i];
      epnl[i] = e.epnl_db;
      clipped = clipped || (std::isfinite(e.epnl_db) && e.epnl_clipped);
      // D = EPNL - PNLTM (heron/levels/epnl.hpp).
      std::snprintf(line, sizeof line, "heron:   %-10s %9.1f %9.1f %10s %14s %9s %11s  %s\n", kCertificationMicrophoneNames[i],
                    m.positions[i][0], m.positions[i][1], db(e.epnl_db).c_str(), db(e.pnltm_db).c_str(),
                    db(e.epnl_db - e.pnltm_db).c_str(), db(e.t_pnltm_s).c_str(),
                    std::isfinite(e.epnl_db) ? (e.epnl_clipped ? "yes" : "no") : "-");
      text += line;
    }
    const double level = CertificationLevel(epnl);
    if (std::isfinite(level)) {
      std::snprintf(line, sizeof line,
                    "heron:   certification level %.2f EPNdB (the arithmetic mean of the three microphones' EPNL)\n",
                    level);
      text += line;
    } else {
      text += "heron:   no certification level: a microphone has no EPNL (no band above its noy threshold)\n";
    }
    if (clipped)
      text += "heron: warning: certification set " + m.set +
              ": a 10 dB-down window reaches the flight's first or last record (EPNL may be low): lengthen the path\n";
  }
  return text;
}

}  // namespace heron
