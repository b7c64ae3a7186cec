// The NORAH2 hemisphere (".hem", the ASCII "generic acoustic data" table that
// EASA's rotorcraft noise model NORAH2 inherits from HELENA): its layout is
// given in EASA NORAH2 D1.5d Appendix A and ECAC Doc 32 Appendix A; the data
// block (one block per PHIOBSAC, one row per THETAOBSAC starting with its
// theta, then one level per band) follows the files NORAH2 ships, as PSU's
// PANAM reads and writes them (docs/norah2_import.md of PsuAeroacoustics/panam).
// docs/OUTPUT-FORMAT.md, "NORAH2 hemisphere", says what HERON writes.
#pragma once

#include <string>

#include "export/results_reader.hpp"

namespace heron {

// Writes `sphere` to `path` (a temporary file the caller renames into place;
// `target` names the final file in messages): the harmonics' energy summed
// into NORAH2's 31 one-third octave bands (10 Hz .. 10 kHz), on its
// 10-degree grid, at 60 m with the ICAO absorption over 60 m added
// (FREEFIELD = 2). Throws heron::InputError when the sphere does not hold
// every direction of that grid, std::runtime_error on a write failure.
void WriteNorah2Hemisphere(const std::string& path, const std::string& target, const SourceSphereField& sphere);

}  // namespace heron
