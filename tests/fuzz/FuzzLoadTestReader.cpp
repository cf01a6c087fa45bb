// libFuzzer harness: the field load-test reader must either read a valid curve or throw dm::RecordError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "record/RecordError.h"
#include "statics/FieldLoadTestReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const dm::LoadTestCurve c = dm::FieldLoadTestReader().read(in, "fuzz.csv");
    c.validate();
  } catch (const dm::RecordError&) {
  }
  return 0;
}
