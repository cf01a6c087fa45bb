// deltamatch-cli built without the widgets (DM_BUILD_GUI=OFF): no figure output.

#include "../CliFigures.h"
#include "../CliCommands.h"

namespace dm::cli {

void ensureFigureApplication() {}

void writeCorrelationFigure(const std::string& path, const Eigen::VectorXd&, const Eigen::VectorXd&, const std::string&,
                            const std::string&, units::System, bool, const FigureSize&) {
  throw InputError("cannot write " + path + ": this deltamatch-cli was built without figures (DM_BUILD_GUI=OFF)");
}

void writeSiteDepthFigure(const std::string& path, const SiteCapacityProfile&, units::System, const FigureSize&) {
  throw InputError("cannot write " + path + ": this deltamatch-cli was built without figures (DM_BUILD_GUI=OFF)");
}

void writeSiteSetupFigure(const std::string& path, const std::string&, const SetupAnalysis&, units::System,
                          const FigureSize&) {
  throw InputError("cannot write " + path + ": this deltamatch-cli was built without figures (DM_BUILD_GUI=OFF)");
}

}  // namespace dm::cli
