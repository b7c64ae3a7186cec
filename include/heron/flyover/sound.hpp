// The flyover as heard at one fixed observer: a pressure signal synthesised
// from its history's harmonics (heron/flyover/history.hpp), each at its
// Doppler-shifted received frequency with continuous phase, and its WAV file
// (32-bit float, mono, calibrated in Pa per full-scale unit;
// docs/OUTPUT-FORMAT.md, "Flyover sound").
//
// Between the steps' centres every harmonic's mean square and received
// frequency follow the monotone cubic Hermite interpolant (Fritsch and
// Carlson, SIAM J. Numer. Anal. 17 (1980) 238): smooth, never negative,
// no overshoot. The phase is the exact integral of that frequency, so it is
// continuous with continuous derivative. Harmonic k is
//   p_k(t) = sqrt(2 m_k(t)) cos(Phi_k(t) - theta_k),  Phi_k(t) = 2 pi int_{t_peak}^t f_k,
// theta_k = atan2(S_k, C_k) at the loudest step (t_peak its centre): there
// the waveform has the rotor's own harmonic phases. The mean square of the
// sum is the history's (harmonics of one source are k f_1 apart, so their
// cross terms average out), and so its A-weighted exposure is the history's
// SEL_A.
#pragma once

#include <string>
#include <vector>

#include "heron/flyover/history.hpp"

namespace heron {

inline constexpr double kWavSampleRateHz = 48000.0;
// The peak is put at -1 dB re full scale.
inline constexpr double kWavPeakFullScale = 0.8912509381337456;  // 10^(-1/20)
// Raised-cosine fade at the sound's start and end, s (the path's ends cut
// the sound off; a fade keeps the cut from clicking).
inline constexpr double kWavFadeS = 0.02;

struct FlyoverSound {
  double sample_rate_hz = kWavSampleRateHz;
  double t_start_s = 0.0;          // reception time of sample 0
  std::vector<double> pressure_pa; // p(t_start + n / rate)
  double peak_pa = 0.0;            // max |p|
  int dropped_harmonics = 0;       // harmonics at or above the Nyquist frequency somewhere (left out)
};

FlyoverSound SynthesiseFlyover(const ObserverHistory& history, double sample_rate_hz = kWavSampleRateHz);

// WAV (RIFF, IEEE float 32-bit, mono, 48 kHz) of one observer's sound via
// libsndfile: samples p / calibration, calibration = peak / kWavPeakFullScale
// Pa per full-scale unit, stated in the file's comment (LIST/INFO ICMT):
//   heron flyover sound; observer=N; x_m=..; y_m=..; z_m=..;
//   calibration_pa_per_unit=C; t_start_s=T; sel_a_db=..; lasmax_db=..
class FlyoverWavSink final : public HistorySink {
 public:
  explicit FlyoverWavSink(const std::string& path);
  ~FlyoverWavSink() override;
  FlyoverWavSink(const FlyoverWavSink&) = delete;
  FlyoverWavSink& operator=(const FlyoverWavSink&) = delete;
  void Write(const ObserverHistory& history) override;
  bool Close() override;
  void Finish() override;
  // One line for the run's summary (after Finish).
  const std::string& Description() const { return description_; }

 private:
  struct State;
  std::unique_ptr<State> state_;
  std::string description_;
};

}  // namespace heron
