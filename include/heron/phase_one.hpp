// Phase I of a case: every rotor's source tables (exact mode) or 1969
// coefficients (heron1 mode), computed once and shared read-only by every
// Phase II worker and block.
#pragma once

#include <memory>

#include "heron/options.hpp"
#include "heron/case.hpp"

namespace heron {

struct PhaseOne;  // src/phase_one_tables.hpp

// Validates the options and, for heron1 mode, the case's 1969
// discretisation (ValidateForHeron1).
std::shared_ptr<const PhaseOne> ComputePhaseOne(const Case& rotor_case, const RunOptions& options);

}  // namespace heron
