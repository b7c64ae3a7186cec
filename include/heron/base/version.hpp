// The program's version (the project version of CMakeLists.txt), as every
// output file and `heron --version` state it.
#pragma once

namespace heron {

const char* ProgramVersion();

}  // namespace heron
