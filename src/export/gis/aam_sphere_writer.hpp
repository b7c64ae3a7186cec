// The AAM/RNM pure-tone source sphere in netCDF-3 classic (libnetcdf): the
// layout the FAA's Advanced Acoustic Model reads, as PSU's PANAM documents
// it ("AAM sphere netCDF", docs/file_formats.md of PsuAeroacoustics/panam)
// and PSU-WOPWOP writes it for pure tones. docs/OUTPUT-FORMAT.md, "AAM
// sphere", lists every variable.
#pragma once

#include <string>

#include "export/results_reader.hpp"

namespace heron {

// Writes `sphere` to `path` (a temporary file the caller renames into place).
// `target` names the final file in messages. Throws std::runtime_error
// naming the file on a netCDF failure.
void WriteAamSphere(const std::string& path, const std::string& target, const SourceSphereField& sphere);

}  // namespace heron
