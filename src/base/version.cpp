#include "heron/base/version.hpp"

namespace heron {

// HERON_VERSION comes from project(VERSION) in CMakeLists.txt.
const char* ProgramVersion() { return HERON_VERSION; }

}  // namespace heron
