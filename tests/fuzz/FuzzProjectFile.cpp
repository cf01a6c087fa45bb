// libFuzzer harness: the project reader must either read or throw dm::RecordError. Records referenced
// by path are resolved in an empty folder, so only embedded copies can load.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "project/ProjectFile.h"
#include "record/RecordError.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    (void)dm::ProjectFile::read(in, "fuzz.dmproj", "/nonexistent-fuzz-folder");
  } catch (const dm::RecordError&) {
  }
  return 0;
}
