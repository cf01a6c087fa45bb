#pragma once
// Subcommands of deltamatch-cli. Each register* adds one subcommand to the app; its callback
// throws on error and main() maps the exception to the exit code (2 = bad input, 1 = internal).

#include <CLI/CLI.hpp>

namespace dm::cli {

void registerInfo(CLI::App& app);      // info RECORD [--json OUT]
void registerDelta(CLI::App& app);     // delta RECORD --out FILE.csv
void registerSimulate(CLI::App& app);  // simulate MODEL.json --out RECORD.csv [--truth TRUTH.json]
void registerMatch(CLI::App& app);     // match RECORD [--method auto|thesis] [--elements N] [--json OUT] [--effect ..]
void registerBatch(CLI::App& app);     // batch RECORD... [--jobs K] [--method ..] [--elements N] --json OUT
                                       // batch --manifest FILE.csv [--shard I/N] --out DIR [--resume] [--jobs K]
void registerMerge(CLI::App& app);     // merge DIR [--json OUT] [--site FILE.dmsite] [--manifest FILE.csv]
void registerStats(
    CLI::App& app);  // stats TABLE.csv --x COLUMN --y COLUMN [--exclude ROWS] [--sigma n-2|n] [--json OUT]
void registerTwins(CLI::App& app);        // twins [--thesis DIR] [--shear SPLIT.csv] [--out DIR]
void registerRecoverySet(CLI::App& app);  // recovery-set --out DIR [--seed S] [--count N] [--pile-model M]
void registerImport(CLI::App& app);       // import FILE --spec MAPPING.json --out RECORD.csv
void registerReport(CLI::App& app);       // report RECORD... --out DIR [--format ..] [--method ..] [--units ..]
void registerCalc(CLI::App& app);
void registerCheck(CLI::App& app);     // check RECORD... [--json OUT] [--limits FILE] [--units si|us] [--strict]
void registerDiagnose(CLI::App& app);  // diagnose RECORD [--json OUT] [--elements N] [--units si|us]    // calc
                                       // <calculator> ... (field calculators, thesis Ch. IV and App. B)
void registerSite(CLI::App& app);      // site create|import|export|list FILE.dmsite ... (the site database)
//! site log|add-blows|match|chart|summary|export-csv|demo: driving logs, matching and charts (issue #19 §2).
void registerSiteDrive(CLI::App& site);

//! Thrown by commands for bad user input that is not a RecordError (exit code 2).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

//! Thrown by a command that finished but must exit with \p code (check --strict: 3).
struct ExitStatus {
  int code = 0;
};

//! Writes \p text to \p path atomically (temporary file in the same folder, then rename).
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace dm::cli
