// deltamatch: the DeltaMatch GUI.
// `deltamatch [FILE|PROJECT.dmproj] [--screenshot FILE.png] [--size WxH] [--match auto|thesis]
//             [--match-all] [--units si|us] [--load-test FILE] [--export-report FILE.pdf]
//             [--save-project FILE.dmproj] [--show traces|match|editor|monitor]`.

#include <cstdio>
#include <optional>
#include <stdexcept>

#include <QApplication>
#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QPixmap>
#include <QSaveFile>
#include <QSize>
#include <QStringList>
#include <QTimer>

#include "AnalysisController.h"
#include "BlowController.h"
#include "DeltaMatchVersion.h"
#include "MainToolBar.h"
#include "MainWindow.h"
#include "ProjectController.h"
#include "widgets/MatchRunner.h"
#include "widgets/RuntimeDirectory.h"

namespace {

//! Parses "WxH" with 100 <= W, H <= 10000; an invalid QSize otherwise.
QSize parseSize(const QString& text) {
  const QStringList parts = text.toLower().split(QLatin1Char('x'));
  if (parts.size() != 2) return {};
  bool okW = false;
  bool okH = false;
  const int w = parts[0].trimmed().toInt(&okW);
  const int h = parts[1].trimmed().toInt(&okH);
  if (!okW || !okH || w < 100 || h < 100 || w > 10000 || h > 10000) return {};
  return {w, h};
}

void printError(const QString& text) { std::fprintf(stderr, "deltamatch: %s\n", qPrintable(text)); }

//! Renders \p window to a PNG through QSaveFile. Returns false (message on stderr) on failure.
bool saveScreenshot(QWidget& window, const QString& path) {
  const QPixmap pixmap = window.grab();
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly) || !pixmap.save(&file, "PNG") || !file.commit()) {
    printError(QStringLiteral("cannot write screenshot %1").arg(path));
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char* argv[]) {
  dm::ensureRuntimeDirectory();  // before Qt looks for it: no "XDG_RUNTIME_DIR not set" on headless runs
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("DeltaMatch"));
  QApplication::setApplicationVersion(QStringLiteral(DM_VERSION_STRING));
  QApplication::setWindowIcon(dm::applicationIcon());
  QGuiApplication::setDesktopFileName(QStringLiteral("io.github.deltamatch.DeltaMatch"));

  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("DeltaMatch: analysis of dynamic pile tests (Rausche 1970)."));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("file"), QStringLiteral("deltamatch-record CSV or project to open."),
                               QStringLiteral("[FILE]"));
  const QCommandLineOption screenshotOption(
      QStringLiteral("screenshot"),
      QStringLiteral("Render the main window to FILE.png once it has laid out, then exit (0 on success)."),
      QStringLiteral("FILE.png"));
  const QCommandLineOption sizeOption(QStringLiteral("size"), QStringLiteral("Window size (default 1600x1000)."),
                                      QStringLiteral("WxH"), QStringLiteral("1600x1000"));
  const QCommandLineOption matchOption(QStringLiteral("match"),
                                       QStringLiteral("Match the opened record (auto or thesis) right away."),
                                       QStringLiteral("METHOD"));
  const QCommandLineOption loadTestOption(QStringLiteral("load-test"),
                                          QStringLiteral("Field static load test to correlate with (R_d)."),
                                          QStringLiteral("FILE"));
  parser.addOption(screenshotOption);
  parser.addOption(sizeOption);
  const QCommandLineOption reportOption(
      QStringLiteral("export-report"),
      QStringLiteral("With --match: write the PDF report of the match, then exit (0 on success); "
                     "with or without --screenshot."),
      QStringLiteral("FILE.pdf"));
  const QCommandLineOption saveOption(QStringLiteral("save-project"),
                                      QStringLiteral("With --screenshot: save the project (after --match) to FILE."),
                                      QStringLiteral("FILE.dmproj"));
  const QCommandLineOption matchAllOption(QStringLiteral("match-all"),
                                          QStringLiteral("With --screenshot: match every blow of the project first."));
  const QCommandLineOption unitsOption(QStringLiteral("units"), QStringLiteral("Display units: si or us."),
                                       QStringLiteral("SYSTEM"));
  const QCommandLineOption showOption(
      QStringLiteral("show"),
      QStringLiteral("Bring a view to the front: traces, match, editor (resistance editor), monitor (run monitor) or "
                     "quality (the Data quality dock, the worst check shaded in the traces)."),
      QStringLiteral("VIEW"));
  parser.addOption(showOption);
  parser.addOption(matchOption);
  parser.addOption(matchAllOption);
  parser.addOption(unitsOption);
  parser.addOption(loadTestOption);
  parser.addOption(reportOption);
  parser.addOption(saveOption);
  parser.process(app);

  const QSize size = parseSize(parser.value(sizeOption));
  if (!size.isValid()) {
    printError(QStringLiteral("--size wants WxH with sides from 100 to 10000, got '%1'").arg(parser.value(sizeOption)));
    return 2;
  }
  const QStringList files = parser.positionalArguments();
  if (files.size() > 1) {
    printError(QStringLiteral("one record at a time, got %1 files").arg(files.size()));
    return 2;
  }

  const QString method = parser.value(matchOption);
  if (parser.isSet(matchOption) && method != QStringLiteral("auto") && method != QStringLiteral("thesis")) {
    printError(QStringLiteral("--match wants auto or thesis, got '%1'").arg(method));
    return 2;
  }

  std::optional<dm::units::System> units;
  if (parser.isSet(unitsOption)) {
    try {
      units = dm::units::parseSystem(parser.value(unitsOption).toStdString());
    } catch (const std::invalid_argument&) {
      printError(QStringLiteral("--units wants si or us, got '%1'").arg(parser.value(unitsOption)));
      return 2;
    }
  }

  const QString show = parser.value(showOption);
  const QStringList views{QStringLiteral("traces"), QStringLiteral("match"), QStringLiteral("editor"),
                          QStringLiteral("monitor"), QStringLiteral("quality")};
  if (parser.isSet(showOption) && !views.contains(show)) {
    printError(QStringLiteral("--show wants traces, match, editor, monitor or quality, got '%1'").arg(show));
    return 2;
  }
  dm::MainWindow window;
  window.resize(size);
  // The load test belongs to the project: it is read once the record or project is open.
  auto loadTest = [&]() {
    QString error;
    if (parser.isSet(loadTestOption) && !window.analysis()->loadLoadTest(parser.value(loadTestOption), &error)) {
      printError(error);
      return false;
    }
    return true;
  };

  if (parser.isSet(reportOption) && !parser.isSet(matchOption)) {
    printError(QStringLiteral("--export-report needs --match auto or --match thesis"));
    return 2;
  }
  if (parser.isSet(screenshotOption) || parser.isSet(reportOption)) {
    // Scripted: no dialogs; a record that cannot be opened is an error on stderr.
    if (!files.isEmpty()) {
      QString error;
      if (!window.openFile(files.front(), &error)) {
        printError(error);
        return 1;
      }
    }
    if (!loadTest()) return 2;
    if (units) window.setUnitSystem(*units);
    window.show();
    const QString path = parser.value(screenshotOption);
    // Let pending layout requests (plots, legends, status bar) run before grabbing.
    const QString saveTo = parser.value(saveOption);
    auto grabLater = [&window, path, saveTo, show] {
      QTimer::singleShot(200, &window, [&window, path, saveTo, show] {
        if (!show.isEmpty()) window.raiseView(show);  // once laid out, so that docks can be resized
        QApplication::processEvents();
        QString error;
        if (!saveTo.isEmpty() && !window.projects()->saveProject(saveTo, &error)) {
          printError(error);
          QApplication::exit(1);
          return;
        }
        QApplication::exit(path.isEmpty() || saveScreenshot(window, path) ? 0 : 1);
      });
    };
    if (parser.isSet(matchAllOption)) {
      QObject::connect(window.blows(), &dm::BlowController::batchFinished, &window, grabLater);
      if (!window.blows()->matchAll()) {
        printError(QStringLiteral("--match-all needs an opened record or project"));
        return 2;
      }
    } else if (parser.isSet(matchOption)) {
      // Grab once the match has been shown (or has failed: the status bar then says why).
      const QString report = parser.value(reportOption);
      QObject::connect(window.analysis(), &dm::AnalysisController::matchShown, &window, [&window, report, grabLater] {
        QString error;
        if (!report.isEmpty() && !window.analysis()->exportReport(report, &error)) {
          printError(error);
          QApplication::exit(1);
          return;
        }
        grabLater();
      });
      QObject::connect(window.analysis()->runner(), &dm::MatchRunner::failed, &window, grabLater);
      if (!window.analysis()->startMatch(method)) {
        printError(QStringLiteral("--match needs an opened record"));
        return 2;
      }
    } else {
      grabLater();
    }
    return QApplication::exec();
  }

  window.show();
  if (!files.isEmpty())
    window.openRecord(files.front());
  else
    window.projects()->offerUntitledRecovery();
  if (!loadTest()) return 2;
  if (units) window.setUnitSystem(*units);
  if (!show.isEmpty()) window.raiseView(show);
  if (parser.isSet(matchOption)) window.analysis()->startMatch(method);
  return QApplication::exec();
}
