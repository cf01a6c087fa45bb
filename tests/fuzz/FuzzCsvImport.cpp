// libFuzzer harness: the generic CSV importer (time, two forces, two accelerations) must either import
// or throw dm::RecordError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "record/CsvImport.h"
#include "record/RecordError.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const dm::CsvImportSpec spec = [] {
    dm::CsvImportSpec s;
    s.columns = {{0, dm::ColumnRole::Time, "ms", 1.0},
                 {1, dm::ColumnRole::Force, "kN", 1.0},
                 {2, dm::ColumnRole::Force, "kN", 1.0},
                 {3, dm::ColumnRole::Acceleration, "g", 1.0},
                 {4, dm::ColumnRole::Acceleration, "g", 1.0}};
    s.pile = dm::PileModel::uniform(18.0, 0.0063, 2.07e11, 7850.0);
    return s;
  }();
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const dm::Record r = dm::importCsv(in, "fuzz.csv", spec);
    r.validate();
  } catch (const dm::RecordError&) {
  }
  return 0;
}
