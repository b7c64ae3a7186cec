// The library's public entry points in one include: read a case, run it
// (snapshot, flyover, sweep), write or export its results.
#pragma once

#include "heron/base/error.hpp"
#include "heron/base/version.hpp"
#include "heron/case/case.hpp"
#include "heron/export/export.hpp"
#include "heron/flyover/flyover.hpp"
#include "heron/input/config_reader.hpp"
#include "heron/input/deck_reader.hpp"
#include "heron/output/sinks.hpp"
#include "heron/run/options.hpp"
#include "heron/run/run.hpp"
#include "heron/sweep/sweep.hpp"
