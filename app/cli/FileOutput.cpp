// Atomic output files for the CLI: a crash or a full disk never leaves a half-written result.

#include <exception>
#include <ostream>

#include "CliCommands.h"
#include "common/AtomicFile.h"

namespace dm::cli {

void writeFileAtomically(const std::string& path, const std::string& text) {
  try {
    dm::writeFileAtomically(path, [&](std::ostream& out) { out << text; });
  } catch (const std::exception& e) {
    throw InputError("cannot write " + path + ": " + e.what());  // exit 2: usually a bad --out path
  }
}

}  // namespace dm::cli
