// CSV output: one row per (rotor or group, observer, harmonic), a plain table
// that pandas, numpy and spreadsheets read without options.

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "heron/writers.hpp"

namespace heron {
namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& reason) {
  throw std::runtime_error("cannot write " + path + ": " + reason);
}

void WriteSpectra(std::FILE* f, const RotorCase& rotor_case, const RotorSpectra& s,
                  const std::string& path) {
  const std::size_t J = rotor_case.observers.size();
  const std::size_t K = static_cast<std::size_t>(s.num_harmonics);
  if (s.frequency_hz.size() != J * K || s.p_cos_pa.size() != J * K || s.p_sin_pa.size() != J * K) {
    Fail(path, "rotor " + s.label + ": spectra are not observers x harmonics");
  }
  for (std::size_t j = 0; j < J; ++j) {
    const Vec3& x = rotor_case.observers[j].position;
    for (std::size_t k = 1; k <= K; ++k) {
      const std::size_t i = j * K + (k - 1);
      // %.17g: every double survives the round trip through text.
      std::fprintf(f, "%s,%zu,%.17g,%.17g,%.17g,%zu,%.17g,%.17g,%.17g,%.17g\n", s.label.c_str(),
                   j + 1, x[0], x[1], x[2], k, s.frequency_hz[i], s.p_cos_pa[i], s.p_sin_pa[i],
                   s.SplDb(static_cast<int>(j), static_cast<int>(k)));
    }
  }
}

}  // namespace

void WriteCsv(const RotorCase& rotor_case, const Footprint& footprint, const std::string& path) {
  // Written beside the target, then renamed: a reader never sees half a file
  // and an existing target survives a failure.
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* f = std::fopen(temp.c_str(), "w");
  if (f == nullptr) Fail(path, std::strerror(errno));
  try {
    std::fputs("rotor,observer,x_m,y_m,z_m,harmonic,frequency_hz,p_cos_pa,p_sin_pa,spl_db\n", f);
    for (const auto& s : footprint.rotors) WriteSpectra(f, rotor_case, s, path);
    for (const auto& s : footprint.groups) WriteSpectra(f, rotor_case, s, path);
    if (std::ferror(f) != 0) Fail(path, std::strerror(errno));
  } catch (...) {
    std::fclose(f);
    std::remove(temp.c_str());
    throw;
  }
  // fclose flushes: a full disk shows up here.
  if (std::fclose(f) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp.c_str());
    Fail(path, reason);
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    Fail(path, ec.message());
  }
}

}  // namespace heron
