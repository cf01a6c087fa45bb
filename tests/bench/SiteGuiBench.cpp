// Issue #19 GUI throughput: switching blows in an event of 10^4 blows takes <= 100 ms, and resident memory
// stays under 500 MB. The blows are switched through the code path of the window (MainWindow off-screen at
// 1366x768: the blow navigator's next/previous, BlowController, ProjectDocument::showSiteBlow loading one
// blow from the file, then every view and dock redrawn for it), so that a switch costs what a user waits.
// The site is made once per run in a temporary file: one end-of-drive event of 10^4 blows, each a copy of
// the bundled record data/toledo_slow_rise.csv (636 samples, 2 + 2 channels, a full-size record) scaled a
// little per blow, every tenth blow with a stored solution and results (about 700 MB of file).
// Counters: rss_MB (VmRSS after the switches of the run, at least 200), rss_200_MB (after 200 switches),
// rss_open_MB (after opening), file_MB (the site file).
// Run: QT_QPA_PLATFORM=offscreen dm_gui_bench --benchmark_filter=Site

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <QApplication>
#include <QStandardPaths>

#include "BlowController.h"
#include "MainWindow.h"
#include "ProjectDocument.h"
#include "SiteSession.h"
#include "SiteTestData.h"
#include "record/RecordReader.h"
#include "site/SiteDatabase.h"
#include "widgets/BlowNavigator.h"

namespace {

namespace fs = std::filesystem;

constexpr int kBlows = 10000;
constexpr int kMinSwitches = 200;

//! VmRSS of this process in MB (0 where /proc is missing).
double residentMB() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      double kB = 0.0;
      status >> kB;
      return kB / 1024.0;
    }
    status.ignore(4096, '\n');
  }
  return 0.0;
}

dm::ProjectSolution benchSolution(int k) {
  dm::ProjectSolution s;
  s.name = "automatic";
  s.method = "auto";
  s.preferred = true;
  const int n = 10;
  s.soil.ultimate_N = Eigen::VectorXd::Constant(n, 8e4 + 10.0 * k);
  s.soil.quake_m = Eigen::VectorXd::Constant(n, 2.5e-3);
  s.soil.damping_Nspm = Eigen::VectorXd::Constant(n, 3e4);
  s.quality.quality = 0.03;
  return s;
}

//! The site file, made on first use and removed at exit.
class BenchSite {
 public:
  BenchSite()
      : m_path((fs::temp_directory_path() / ("dm_gui_bench_site_" + std::to_string(getpid()) + ".dmsite")).string()) {
    const dm::Record base = dm::RecordReader().readFile(std::string(DM_SOURCE_DIR) + "/data/toledo_slow_rise.csv");
    dm::SiteDatabase db = dm::SiteDatabase::create(m_path, {"bench", dm::units::System::SI, ""}, "bench");
    // Only the generator skips the fsync of each blow's transaction; the window opens the file as always.
    db.connection().exec("PRAGMA synchronous = OFF");
    dm::SitePile pile;
    pile.name = "P-1";
    pile.pile = base.pile;
    dm::SiteEvent event;
    event.pileId = db.addPile(pile);
    event.dateTime = "2026-06-01";
    const std::int64_t eventId = db.addEvent(event);
    for (int k = 0; k < kBlows; ++k) {
      dm::SiteBlow b;
      b.eventId = eventId;
      b.number = k + 1;
      b.depth_m = 5.0 + 0.002 * k;
      b.dataQuality = dm::QualityStatus::Pass;
      b.blow.record = base;
      b.blow.record.blow = std::to_string(k + 1);
      const double scale = 1.0 + 1e-5 * k;  // every record its own
      for (Eigen::VectorXd& f : b.blow.record.force_N) f *= scale;
      if (k % 10 == 0) b.blow.solutions.push_back(benchSolution(k));
      db.addBlow(b);
    }
  }
  ~BenchSite() { dm::test::removeSiteFiles(m_path); }
  BenchSite(const BenchSite&) = delete;
  BenchSite& operator=(const BenchSite&) = delete;
  BenchSite(BenchSite&&) = delete;
  BenchSite& operator=(BenchSite&&) = delete;

  [[nodiscard]] const std::string& path() const { return m_path; }

 private:
  std::string m_path;
};

QApplication& app() {
  if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
  QStandardPaths::setTestModeEnabled(true);  // no recent files or recovery in the user's settings
  static int argc = 1;
  static char name[] = "dm_gui_bench";
  static char* argv[] = {name, nullptr};
  static QApplication application(argc, argv);
  return application;
}

void BM_SiteSwitchBlowInLargeEvent(benchmark::State& state) {
  static const BenchSite site;  // made before the window, so that its memory is not the window's
  QApplication& application = app();
  dm::MainWindow window;
  window.resize(1366, 768);
  window.show();
  QApplication::processEvents();
  QString error;
  if (!window.openFile(QString::fromStdString(site.path()), &error)) {
    state.SkipWithError(error.toStdString().c_str());
    return;
  }
  QApplication::processEvents();
  const double rssOpen = residentMB();
  dm::BlowNavigator* navigator = window.blows()->navigator();
  const dm::SiteSession* session = window.document()->site();
  if (!session || session->blows().size() != static_cast<std::size_t>(kBlows)) {
    state.SkipWithError("the site's event was not listed");
    return;
  }
  int switches = 0;
  double rss200 = 0.0;
  bool forward = true;
  auto step = [&] {
    // Next blow, as PgDown or the navigator's button does; back again at the end of the event.
    if (forward ? !navigator->next() : !navigator->previous()) {
      forward = !forward;
      (void)(forward ? navigator->next() : navigator->previous());
    }
    QApplication::processEvents();  // the views' deferred layout and repaint belong to the switch
    // What the event loop does after each event: objects the views gave up with deleteLater() go (outside
    // exec() processEvents() keeps them, and they would look like memory growing with the blows seen).
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
    if (++switches == kMinSwitches) rss200 = residentMB();
  };
  for (auto _ : state) step();
  while (switches < kMinSwitches) step();  // after the timed loop: for the memory after 200 switches
  state.counters["rss_open_MB"] = rssOpen;
  state.counters["rss_200_MB"] = rss200;
  state.counters["rss_MB"] = residentMB();
  state.counters["file_MB"] = static_cast<double>(fs::file_size(site.path())) / 1e6;
  state.counters["switches"] = switches;
  state.counters["blows"] = static_cast<double>(session->blows().size());
  state.counters["blow_shown"] = session->row() + 1;
  (void)application;
}

BENCHMARK(BM_SiteSwitchBlowInLargeEvent)->Unit(benchmark::kMillisecond)->MinTime(5.0);

}  // namespace
