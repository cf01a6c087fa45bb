// deltamatch-cli import FILE --spec MAPPING.json --out RECORD.csv [--units si|us]
// Converts a generic CSV/ASCII file into a deltamatch-record with a saved column mapping
// (core/record/CsvImportSpecJson.h). A mapping without "columns" is completed by the autodetection
// (core/record/CsvAutodetection.h), so it may hold only the pile. Errors name the file and the line; nothing
// is written then.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "CliCommands.h"
#include "record/CsvImport.h"
#include "record/CsvImportSpecJson.h"
#include "record/RecordWriter.h"

namespace dm::cli {

void registerImport(CLI::App& app) {
  auto file = std::make_shared<std::string>();
  auto spec = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto unitsText = std::make_shared<std::string>("si");
  auto* cmd = app.add_subcommand("import", "Convert a generic CSV file to a deltamatch-record with a saved mapping");
  cmd->add_option("FILE", *file, "CSV/ASCII file from an instrument or a spreadsheet")->required();
  cmd->add_option("--spec", *spec,
                  "import mapping JSON (columns, units, pile; README). Without \"columns\" the delimiter, decimal "
                  "separator, header line, column roles and units are detected from FILE's header (e.g. "
                  "'t [ms]; F1 [kN]; A1 [g]'); the pile is always needed")
      ->required();
  cmd->add_option("--out", *out, "deltamatch-record CSV to write")->required();
  cmd->add_option("--units", *unitsText, "units of the written record: si (default) or us")
      ->check(CLI::IsMember({"si", "us"}));
  cmd->callback([=] {
    std::vector<std::string> notes;
    const CsvImportSpec s = readImportSpec(*spec, *file, &notes);
    for (const std::string& n : notes) std::cout << *file << ": detected " << n << "\n";
    const Record r = importCsv(*file, s);
    RecordWriter(units::parseSystem(*unitsText)).writeFile(r, *out);
    std::cout << *file << ": " << r.sampleCount() << " samples, " << r.force_N.size() << " force and "
              << r.motion.size() << " motion channels; wrote " << *out << "\n";
  });
}

}  // namespace dm::cli
