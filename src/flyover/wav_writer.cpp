// The WAV of a flyover's sound at one observer (heron/flyover/sound.hpp),
// through libsndfile, written beside the target and renamed on Finish.
// libsndfile is loaded by the first WAV written (dlopen), not by every run:
// it and its codecs (FLAC, Vorbis, Opus, MPEG) are seven more libraries to
// map at start-up, 1.3 ms and about 90 page faults (BENCHMARKS.md).

#include <dlfcn.h>
#include <sndfile.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "heron/base/error.hpp"
#include "heron/flyover/sound.hpp"
#include "heron/base/output_file.hpp"

namespace heron {
namespace {

// The libsndfile functions the writer calls, from the shared library of
// Debian's libsndfile1 (the ABI of <sndfile.h>, soname 1).
struct Sndfile {
  decltype(&sf_open) open = nullptr;
  decltype(&sf_strerror) strerror = nullptr;
  decltype(&sf_command) command = nullptr;
  decltype(&sf_set_string) set_string = nullptr;
  decltype(&sf_write_float) write_float = nullptr;
  decltype(&sf_close) close = nullptr;
  std::string problem;  // why it could not be loaded; empty once loaded
};

template <class F>
void Bind(void* library, const char* name, F& f, std::string& problem) {
  f = reinterpret_cast<F>(dlsym(library, name));
  if (f == nullptr && problem.empty()) problem = std::string("libsndfile.so.1 has no ") + name;
}

// Loaded once per process (thread-safe static); never unloaded.
const Sndfile& LoadSndfile() {
  static const Sndfile api = [] {
    Sndfile a;
    void* library = dlopen("libsndfile.so.1", RTLD_NOW | RTLD_LOCAL);
    if (library == nullptr) {
      const char* why = dlerror();
      a.problem = std::string("cannot load libsndfile (Debian: libsndfile1): ") + (why != nullptr ? why : "dlopen failed");
      return a;
    }
    Bind(library, "sf_open", a.open, a.problem);
    Bind(library, "sf_strerror", a.strerror, a.problem);
    Bind(library, "sf_command", a.command, a.problem);
    Bind(library, "sf_set_string", a.set_string, a.problem);
    Bind(library, "sf_write_float", a.write_float, a.problem);
    Bind(library, "sf_close", a.close, a.problem);
    return a;
  }();
  return api;
}

}  // namespace

struct FlyoverWavSink::State {
  std::string path;
  AtomicOutputFile out;
  bool written = false;
  explicit State(const std::string& target) : path(target), out(target) {}
};

FlyoverWavSink::FlyoverWavSink(const std::string& path) : state_(std::make_unique<State>(path)) {}

FlyoverWavSink::~FlyoverWavSink() = default;

void FlyoverWavSink::Write(const ObserverHistory& history) {
  State& s = *state_;
  if (s.written) throw std::logic_error("FlyoverWavSink: one observer per file");
  s.written = true;
  const FlyoverSound sound = SynthesiseFlyover(history, kWavSampleRateHz);
  if (!(sound.peak_pa > 0.0) || !std::isfinite(sound.peak_pa)) {
    ThrowCannotWrite(s.path, "observer " + std::to_string(history.observer) + ": no sound to write (peak " +
                     FormatNumber(sound.peak_pa) + " Pa)");
  }
  const double calibration = sound.peak_pa / kWavPeakFullScale;  // Pa per full-scale unit
  std::vector<float> samples(sound.pressure_pa.size());
  for (std::size_t n = 0; n < samples.size(); ++n) samples[n] = static_cast<float>(sound.pressure_pa[n] / calibration);

  const Sndfile& sf = LoadSndfile();
  if (!sf.problem.empty()) ThrowCannotWrite(s.path, sf.problem);
  SF_INFO info{};
  info.samplerate = static_cast<int>(kWavSampleRateHz);
  info.channels = 1;
  info.format = SF_FORMAT_WAV | SF_FORMAT_FLOAT;
  SNDFILE* f = sf.open(s.out.temp_path().c_str(), SFM_WRITE, &info);
  if (f == nullptr) ThrowCannotWrite(s.path, sf.strerror(nullptr));
  const Vec3& x = history.position;
  const std::string comment =
      "heron flyover sound; observer=" + std::to_string(history.observer) + "; x_m=" + FormatNumber(x[0]) +
      "; y_m=" + FormatNumber(x[1]) + "; z_m=" + FormatNumber(x[2]) +
      "; calibration_pa_per_unit=" + FormatNumber(calibration) + "; t_start_s=" + FormatNumber(sound.t_start_s) +
      "; sel_a_db=" + FormatNumber(history.exposure.sel_a_db) + "; lasmax_db=" + FormatNumber(history.exposure.lasmax_db);
  // No PEAK chunk (it holds the time of writing: the file would differ from
  // run to run); string chunks go before the data in a WAV: set them first.
  sf.command(f, SFC_SET_ADD_PEAK_CHUNK, nullptr, SF_FALSE);
  const bool tagged = sf.set_string(f, SF_STR_COMMENT, comment.c_str()) == 0 &&
                      sf.set_string(f, SF_STR_SOFTWARE, (std::string("heron ") + ProgramVersion()).c_str()) == 0;
  const sf_count_t wrote = tagged ? sf.write_float(f, samples.data(), static_cast<sf_count_t>(samples.size())) : 0;
  const std::string error = sf.strerror(f);
  const int closed = sf.close(f);
  if (!tagged || wrote != static_cast<sf_count_t>(samples.size()) || closed != 0) ThrowCannotWrite(s.path, error);

  char line[512];
  std::snprintf(line, sizeof line,
                "wav: %s: observer %zu, %.3f s at %.0f Hz (float), peak %.6g Pa, calibration %.6g Pa per full-scale "
                "unit (peak at -1 dBFS), SEL_A %.2f dB%s",
                s.path.c_str(), history.observer, static_cast<double>(samples.size()) / kWavSampleRateHz,
                kWavSampleRateHz, sound.peak_pa, calibration, history.exposure.sel_a_db,
                sound.dropped_harmonics > 0
                    ? (", " + std::to_string(sound.dropped_harmonics) + " harmonic(s) above Nyquist left out").c_str()
                    : "");
  description_ = line;
}

bool FlyoverWavSink::Close() {
  if (!state_->written) ThrowCannotWrite(state_->path, "no observer's history was written");
  return true;
}

void FlyoverWavSink::Finish() {
  Close();
  state_->out.Commit();
}

}  // namespace heron
