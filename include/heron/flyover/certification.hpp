// The certification microphones' results of a flyover (a set of
// `type = "certification"`, heron/case/observers.hpp): each microphone's
// EPNL, PNLTM and duration correction, and the flight's certification level,
// the arithmetic mean of the three microphones' EPNL (ICAO Annex 16 Vol I
// Chapter 8 takes a helicopter's noise level at the flight path reference
// point from the three measurement points together, the centre and the two
// 150 m sidelines; 14 CFR Part 36 Appendix H measures every flight at all
// three stations, H36.101(b)(2), H36.111).
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "heron/flyover/flyover.hpp"

namespace heron {

// The mean of the three microphones' EPNL (EPNdB); -infinity when one has none.
double CertificationLevel(std::span<const double, 3> epnl_db);

struct CertificationMicrophones {
  std::string set;                   // the set's name
  CertificationLayout layout;        // where it was placed
  std::array<Vec3, 3> positions{};   // centre, left, right, m
  std::array<Exposure, 3> exposures{};
};

// Whether a run of rotor_case has a certification set (whose summary the
// command line prints at the end).
bool HasCertificationMicrophones(const Case& rotor_case);

// Keeps what the run hands its sinks of every certification set.
class CertificationSummarySink final : public ExposureSink {
 public:
  // `aircraft`: the run's tone-correction start band (RunOptions::aircraft),
  // which the report names when it is the aeroplane's.
  explicit CertificationSummarySink(Aircraft aircraft = Aircraft::kHelicopter) : aircraft_(aircraft) {}
  void WriteBlock(const ExposureBlock& block) override;
  bool Close(const ConvergenceSummary& /*convergence*/) override { return true; }
  void Finish(const ConvergenceSummary& /*convergence*/) override {}
  const std::vector<CertificationMicrophones>& sets() const { return sets_; }
  // The summary the command line prints, lines starting with "heron: ".
  std::string Report() const;

 private:
  Aircraft aircraft_;
  std::vector<CertificationMicrophones> sets_;
};

}  // namespace heron
