// Writers of results: CSV, HDF5 and the text report in the spirit of the
// 1969 print. Each writes to a temporary file beside the target and renames
// it on success, so no partial file is ever left.
#pragma once

#include <ostream>
#include <string>

#include "heron/footprint.hpp"
#include "heron/rotor_case.hpp"

namespace heron {

// Header: rotor,observer,x_m,y_m,z_m,harmonic,frequency_hz,p_cos_pa,p_sin_pa,spl_db
void WriteCsv(const RotorCase& rotor_case, const Footprint& footprint, const std::string& path);
void WriteHdf5(const RotorCase& rotor_case, const Footprint& footprint, const std::string& path);
void WriteReport(const RotorCase& rotor_case, const Footprint& footprint, std::ostream& out);

const char* ProgramVersion();

}  // namespace heron
