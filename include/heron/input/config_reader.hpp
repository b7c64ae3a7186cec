// The TOML case: everything a deck can say, with named keys and explicit
// units (`units = "si"` or `"imperial"`); angles in degrees unless the key
// ends in `_rad`. The layout is documented in README.md and configs/.
#pragma once

#include <string>

#include "heron/case/case.hpp"

namespace heron {

// Parses TOML text; `file_name` is used in messages. Throws InputError naming
// the key path (and line:column where toml++ gives one).
Case ParseConfig(const std::string& text, const std::string& file_name);
Case ReadConfig(const std::string& path);

// Reads a TOML case (*.toml) or a HERON 1 card deck (anything else).
Case ReadCase(const std::string& path);

}  // namespace heron
