#include "cli/output_checks.hpp"

#include "heron/base/error.hpp"
#include "heron/base/output_file.hpp"

namespace heron::cli {

void CheckOutputPaths(const std::vector<NamedPath>& inputs, const std::vector<NamedPath>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& out = outputs[i];
    for (const NamedPath& in : inputs) {
      if (SameFile(out.path, in.path)) {
        ThrowInputError(out.what + " " + out.path, "", "an output path other than the inputs",
                        in.what + " " + in.path + " (the same file)");
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (SameFile(out.path, outputs[j].path)) {
        ThrowInputError(out.what + " " + out.path, "", "a path of its own for each output",
                        "the path of " + outputs[j].what + " " + outputs[j].path + " (the same file)");
      }
    }
  }
}

void CheckOutputsWritable(const std::vector<NamedPath>& outputs) {
  for (const NamedPath& out : outputs) CheckWritable(out.path);
}

}  // namespace heron::cli
