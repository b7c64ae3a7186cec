#include "heron/run/options.hpp"

#include <string>

namespace heron {

void RunOptions::Validate() const {
  ModelOptions::Validate();
  if (threads < 0) throw InputError("expected --threads >= 0 (0 = all cores), found " + std::to_string(threads));
}

}  // namespace heron
