// deltamatch-cli: the headless face of the DeltaMatch engine.
// Exit codes: 0 success, 2 bad input (message on stderr), 1 internal error, 3 check --strict found a failure.

#include <exception>
#include <iostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "CliCommands.h"
#include "DeltaMatchVersion.h"
#include "record/RecordError.h"

int main(int argc, char** argv) {
  CLI::App app{"deltamatch-cli: dynamic pile test analysis (Rausche 1970) without a GUI"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "deltamatch-cli " DM_VERSION_STRING, "Print the version and exit");
  dm::cli::registerInfo(app);
  dm::cli::registerDelta(app);
  dm::cli::registerSimulate(app);
  dm::cli::registerMatch(app);
  dm::cli::registerBatch(app);
  dm::cli::registerMerge(app);
  dm::cli::registerStats(app);
  dm::cli::registerCalc(app);
  dm::cli::registerTwins(app);
  dm::cli::registerRecoverySet(app);
  dm::cli::registerReport(app);
  dm::cli::registerImport(app);
  dm::cli::registerDiagnose(app);
  dm::cli::registerCheck(app);
  dm::cli::registerSite(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  } catch (const dm::cli::ExitStatus& e) {
    return e.code;
  } catch (const dm::RecordError& e) {
    std::cerr << "deltamatch-cli: error: " << e.what() << "\n";
    return 2;
  } catch (const dm::cli::InputError& e) {
    std::cerr << "deltamatch-cli: error: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "deltamatch-cli: error: " << e.what() << "\n";
    return 2;
  } catch (const nlohmann::json::exception& e) {
    std::cerr << "deltamatch-cli: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "deltamatch-cli: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
