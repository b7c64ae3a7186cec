// The TOML case: everything a deck can say, with named keys and explicit
// units (`units = "si"` or `"imperial"`); angles in degrees unless the key
// ends in `_rad`. The layout is documented in README.md and configs/.
#pragma once

#include <string>

#include "heron/rotor_case.hpp"

namespace heron {

// Parses TOML text; `file_name` is used in messages. Throws InputError naming
// the key path (and line:column where toml++ gives one).
RotorCase ParseConfig(const std::string& text, const std::string& file_name);
RotorCase ReadConfig(const std::string& path);

// Reads a TOML case (*.toml) or a HERON 1 card deck (anything else).
RotorCase ReadCase(const std::string& path);

}  // namespace heron
