// libFuzzer target: the TOML case reader including its validation
// (ParseConfig, which calls Validate, then ValidateForHeron1). Any input may
// be rejected, but only with heron::InputError: any other exception escapes,
// terminates and is reported as a crash, as are sanitizer findings and hangs
// (tools/fuzz.sh).

#include <cstddef>
#include <cstdint>
#include <string>

#include "heron/input/config_reader.hpp"
#include "heron/base/error.hpp"
#include "heron/case/case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const heron::Case rotor_case = heron::ParseConfig(text, "fuzz.toml");
    heron::Validate(rotor_case);  // ParseConfig validated: must pass again
    heron::ValidateForHeron1(rotor_case);
  } catch (const heron::InputError& e) {
    // The message must name the file: every rejection says where.
    if (std::string(e.what()).find("fuzz.toml") == std::string::npos) __builtin_trap();
  }
  return 0;
}
