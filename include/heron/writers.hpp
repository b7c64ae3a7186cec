// Writers of results: CSV, HDF5 and the text report in the spirit of the
// 1969 print. Each writes to a temporary file beside the target and renames
// it on success, so no partial file is ever left.
#pragma once

#include <memory>
#include <ostream>
#include <span>
#include <string>

#include "heron/footprint.hpp"
#include "heron/rotor_case.hpp"

namespace heron {

// Header: rotor,observer,x_m,y_m,z_m,harmonic,frequency_hz,p_cos_pa,p_sin_pa,spl_db
void WriteCsv(const RotorCase& rotor_case, const Footprint& footprint, const std::string& path);
// The CSV written block by block: the header, then each block's rows (by
// rotor or group, observer, harmonic); observer numbers count through the
// whole run (`first` is the block's offset).
class CsvFootprintWriter {
 public:
  explicit CsvFootprintWriter(const std::string& path);
  ~CsvFootprintWriter();
  CsvFootprintWriter(const CsvFootprintWriter&) = delete;
  CsvFootprintWriter& operator=(const CsvFootprintWriter&) = delete;
  void WriteBlock(std::span<const Vec3> positions, std::size_t first, const Footprint& block);
  void Finish();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The HDF5 file of docs/OUTPUT-FORMAT.md for the case's plain observer list
// (group "points"), in one go.
void WriteHdf5(const RotorCase& rotor_case, const Footprint& footprint, const std::string& path);

// The same file written set by set and block by block, so that memory stays
// bounded for any grid: BeginSet, then WriteBlock for consecutive blocks of
// its observers (grid blocks hold whole rows), then Finish. The file is a
// temporary beside `path` until Finish renames it; destroying the writer
// before Finish removes it.
// Deflate level of the HDF5 datasets by default. Level 1: on a 10^6-observer
// grid the file is 0.7 % larger than at level 4 and written 10 % faster;
// without compression it is 40 % larger and the run 2.6x faster (deflate,
// in the writing thread, is then most of the run: BENCHMARKS.md).
constexpr int kDefaultHdf5Compression = 1;

class Hdf5FootprintWriter {
 public:
  // compression: 0 = none, 1..9 = deflate level (after the byte shuffle).
  Hdf5FootprintWriter(const std::string& path, const RotorCase& rotor_case, Mode mode,
                      bool as_printed, const std::string& history,
                      int compression = kDefaultHdf5Compression);
  ~Hdf5FootprintWriter();
  Hdf5FootprintWriter(const Hdf5FootprintWriter&) = delete;
  Hdf5FootprintWriter& operator=(const Hdf5FootprintWriter&) = delete;

  void BeginSet(const ObserverSet& set);
  void WriteBlock(std::size_t first, const Footprint& block);
  void Finish(const ConvergenceSummary& convergence);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

// The plain list as an observer set named "points".
ObserverSet PointsSet(const RotorCase& rotor_case);
void WriteReport(const RotorCase& rotor_case, const Footprint& footprint, std::ostream& out);

const char* ProgramVersion();

}  // namespace heron
