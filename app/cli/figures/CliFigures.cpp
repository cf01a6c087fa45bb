// deltamatch-cli figure output through the widgets, off-screen.

#include "../CliFigures.h"

#include <cstdlib>
#include <memory>

#include <QApplication>
#include <QString>

#include "../CliCommands.h"
#include "widgets/CorrelationView.h"
#include "widgets/FigureExporter.h"
#include "widgets/RuntimeDirectory.h"
#include "widgets/SiteDepthView.h"
#include "widgets/SiteSetupView.h"

namespace dm::cli {

namespace {

//! The QApplication the views need. Without a display the off-screen platform is used, so the CLI runs
//! headless (CI, servers) without xvfb.
void ensureApplication() {
  if (QApplication::instance() != nullptr) return;
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY") &&
      qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
    qputenv("QT_QPA_PLATFORM", "offscreen");
  ensureRuntimeDirectory();  // Qt asks for XDG_RUNTIME_DIR at start-up; the CLI runs where none is set
  static int argc = 1;
  static char name[] = "deltamatch-cli";
  static char* argv[] = {name, nullptr};
  static QApplication app(argc, argv);
}

}  // namespace

void ensureFigureApplication() { ensureApplication(); }

namespace {

void exportOrThrow(QwtPlot* plot, const std::string& path, const FigureSize& size) {
  const auto status =
      FigureExporter::renderTo(plot, QString::fromStdString(path), QSize(size.width_px, size.height_px), size.dpi);
  if (status != FigureExporter::Status::Ok)
    throw InputError("cannot write " + path + ": " + FigureExporter::statusText(status).toStdString());
}

}  // namespace

void writeCorrelationFigure(const std::string& path, const Eigen::VectorXd& x_N, const Eigen::VectorXd& y_N,
                            const std::string& xName, const std::string& yName, units::System system, bool sigmaN,
                            const FigureSize& size) {
  if (!FigureExporter::formatFor(QString::fromStdString(path)))
    throw InputError("cannot write " + path + ": the figure format follows the suffix: .png, .svg or .pdf");
  ensureApplication();
  CorrelationView view;
  view.setData(x_N, y_N, QString::fromStdString(xName), QString::fromStdString(yName), system,
               sigmaN ? LinearRegression::Denominator::N : LinearRegression::Denominator::NMinus2);
  view.setTitle(QStringLiteral("%1 against %2\n%3")
                    .arg(QString::fromStdString(yName), QString::fromStdString(xName), view.statisticsText()));
  exportOrThrow(&view, path, size);
}

void writeSiteDepthFigure(const std::string& path, const SiteCapacityProfile& profile, units::System system,
                          const FigureSize& size) {
  if (!FigureExporter::formatFor(QString::fromStdString(path)))
    throw InputError("cannot write " + path + ": the figure format follows the suffix: .png, .svg or .pdf");
  ensureApplication();
  SiteDepthView view;
  view.setUnitSystem(system);
  view.setProfile(profile);
  exportOrThrow(&view, path, size);
}

void writeSiteSetupFigure(const std::string& path, const std::string& pileName, const SetupAnalysis& analysis,
                          units::System system, const FigureSize& size) {
  if (!FigureExporter::formatFor(QString::fromStdString(path)))
    throw InputError("cannot write " + path + ": the figure format follows the suffix: .png, .svg or .pdf");
  ensureApplication();
  SiteSetupView view;
  view.setUnitSystem(system);
  view.setAnalysis(pileName, analysis);
  exportOrThrow(&view, path, size);
}

}  // namespace dm::cli
