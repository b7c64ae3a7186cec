// `heron run CASE` for a case with [flight]: the flyover run, its CSV and
// HDF5 outputs (heron/flyover/flyover.hpp).
#pragma once

#include <chrono>
#include <string>

#include "cli/run_command.hpp"
#include "heron/case/case.hpp"

namespace heron::cli {

// Runs the flyover of `rotor_case` with the outputs `args` names; returns the
// exit status. Throws InputError for options a flyover does not take
// (--report) before any output file is created.
int RunFlyoverCommand(RunArguments& args, const Case& rotor_case, const std::string& history,
                      bool default_output, std::chrono::steady_clock::time_point start);

}  // namespace heron::cli
