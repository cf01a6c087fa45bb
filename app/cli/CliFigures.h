#pragma once
// Figure output of deltamatch-cli. Built with the widgets (DM_BUILD_GUI=ON) the figures are rendered
// off-screen by the same views the GUI shows (FigureExporter); without them, asking for a figure is an
// input error that says how to get one.

#include <string>

#include <Eigen/Core>

#include "site/SetupAnalysis.h"
#include "site/SiteCapacityProfile.h"
#include "units/Units.h"

namespace dm::cli {

//! Size and resolution of a figure file.
struct FigureSize {
  int width_px = 900;
  int height_px = 700;
  int dpi = 96;
};

//! Creates the QApplication the views need (off-screen when there is no display); no-op without the GUI build.
void ensureFigureApplication();

//! Parses "WxH" (e.g. "1200x800"); throws InputError.
FigureSize parseFigureSize(const std::string& text, int dpi);

//! Predicted vs measured with the fit and +-sigma lines (3.5), (3.6), as in Figs. 3.50-3.52, written to
//! \p path (.png, .svg or .pdf). x and y in N. Throws InputError when the figure cannot be written.
void writeCorrelationFigure(const std::string& path, const Eigen::VectorXd& x_N, const Eigen::VectorXd& y_N,
                            const std::string& xName, const std::string& yName, units::System system, bool sigmaN,
                            const FigureSize& size);

//! Capacity against depth of a pile's end-of-drive blows (SiteDepthView) written to \p path. Throws InputError
//! when the figure cannot be written.
void writeSiteDepthFigure(const std::string& path, const SiteCapacityProfile& profile, units::System system,
                          const FigureSize& size);
//! The set-up chart of pile \p pileName (SiteSetupView) written to \p path. Throws InputError when the figure
//! cannot be written.
void writeSiteSetupFigure(const std::string& path, const std::string& pileName, const SetupAnalysis& analysis,
                          units::System system, const FigureSize& size);

}  // namespace dm::cli
