// libFuzzer target: the HERON 1 card-deck reader and every check a deck goes
// through before the engine runs (ParseDeck -> ToCase, which calls
// Validate -> ValidateForHeron1). Any input may be rejected, but only with
// heron::InputError: any other exception escapes, terminates and is reported
// as a crash, as are sanitizer findings and hangs (tools/fuzz.sh).

#include <cstddef>
#include <cstdint>
#include <string>

#include "heron/input/deck_reader.hpp"
#include "heron/base/error.hpp"
#include "heron/case/case.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const heron::DeckCards cards = heron::ParseDeck(text, "fuzz.deck");
    const heron::Case rotor_case = heron::ToCase(cards);
    heron::Validate(rotor_case);  // ToCase validated: must pass again
    heron::ValidateForHeron1(rotor_case);
  } catch (const heron::InputError& e) {
    // The message must name the file: every rejection says where.
    if (std::string(e.what()).find("fuzz.deck") == std::string::npos) __builtin_trap();
  }
  return 0;
}
