// libFuzzer harness: the deltamatch-record reader must either parse or throw dm::RecordError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "record/RecordError.h"
#include "record/RecordReader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const dm::Record r = dm::RecordReader().read(in, "fuzz.csv");
    r.validate();  // whatever the reader accepts is a valid record
  } catch (const dm::RecordError&) {
  }
  return 0;
}
