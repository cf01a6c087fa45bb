// deltamatch-cli built without the widgets: `report` exists but says how to get it.

#include <memory>
#include <string>
#include <vector>

#include "../CliCommands.h"

namespace dm::cli {

void registerReport(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("report", "Standard figures and a PDF report (needs the GUI build)");
  cmd->allow_extras();
  cmd->callback([] { throw InputError("report: this deltamatch-cli was built without figures (DM_BUILD_GUI=OFF)"); });
}

}  // namespace dm::cli
