// The report figures and the PDF report (issue: report figures): every standard figure renders to PNG
// (requested size, visible content, every curve's pen colour present), SVG (well-formed XML with paths)
// and PDF (one page); the report PDF has the expected page count and its text has the capacity; three
// figures are compared with committed golden PNGs.

#include <gtest/gtest.h>
#include <qwt_plot_curve.h>
#include <qwt_text.h>
#include <QFile>
#include <QHash>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QXmlStreamReader>

#include "ImageCompare.h"
#include "quality/QualityCheckText.h"
#include "record/RecordReader.h"
#include "report/BlowReportData.h"
#include "statics/FieldLoadTestReader.h"
#include "widgets/FigureExporter.h"
#include "widgets/ReportDocument.h"
#include "widgets/StandardFigures.h"

namespace {

QString source(const char* rel) { return QStringLiteral(DM_SOURCE_DIR "/") + QString::fromLatin1(rel); }

//! f60_mixed matched by the thesis routine (deterministic), with the bundled field load test.
const dm::BlowReportData& f60() {
  static const dm::BlowReportData d = [] {
    dm::MatchRequest req;
    req.method = dm::MatchMethod::Thesis;
    const auto test = dm::FieldLoadTestReader().readFile(source("data/loadtests/f60_field.csv").toStdString());
    return dm::prepareBlowReport(dm::RecordReader().readFile(source("data/f60_mixed.csv").toStdString()),
                                 "data/f60_mixed.csv", req, test, "2026-01-01");
  }();
  return d;
}

//! Three "blows" for the project figures: the f60 result with S_p and R_d shifted.
const std::vector<dm::BlowReportData>& project() {
  static const std::vector<dm::BlowReportData> p = [] {
    std::vector<dm::BlowReportData> v(3, f60());
    for (int k = 0; k < 3; ++k) {
      v[static_cast<std::size_t>(k)].match.solution.precompression_N += 100e3 * k;
      v[static_cast<std::size_t>(k)].correlation->rd_N = *f60().correlation->rd_N + 90e3 * k + (k == 1 ? 20e3 : 0.0);
    }
    return v;
  }();
  return p;
}

std::vector<const dm::BlowReportData*> projectPointers() {
  std::vector<const dm::BlowReportData*> v;
  for (const auto& d : project()) v.push_back(&d);
  return v;
}

double foregroundFraction(const QImage& image) {
  QHash<QRgb, int> counts;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) ++counts[image.pixel(x, y)];
  int background = 0;
  for (auto it = counts.constBegin(); it != counts.constEnd(); ++it) background = std::max(background, it.value());
  const double total = static_cast<double>(image.width()) * image.height();
  return (total - background) / total;
}

int pixelsNear(const QImage& image, const QColor& c, int tol = 30) {
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QColor p = image.pixelColor(x, y);
      if (std::abs(p.red() - c.red()) <= tol && std::abs(p.green() - c.green()) <= tol &&
          std::abs(p.blue() - c.blue()) <= tol)
        ++n;
    }
  return n;
}

int pdfPages(const QString& path) {
  QFile f(path);
  if (!f.open(QIODevice::ReadOnly)) return -1;
  // Page objects are "/Type /Page"; the page tree is "/Type /Pages".
  const QByteArray bytes = f.readAll();
  return static_cast<int>(bytes.count("/Type /Page") - bytes.count("/Type /Pages"));
}

QString run(const QString& program, const QStringList& args) {
  QProcess p;
  p.start(program, args);
  if (!p.waitForFinished(60000) || p.exitCode() != 0) return {};
  return QString::fromUtf8(p.readAllStandardOutput());
}

TEST(StandardFigures, EveryFigureRendersToPngSvgAndPdf) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  const auto blows = projectPointers();
  ASSERT_EQ(dm::standardFigures().size(), 12U);
  for (const auto& info : dm::standardFigures()) {
    SCOPED_TRACE(info.key);
    QString why;
    auto fig = dm::makeStandardFigure(info.id, blows, dm::units::System::SI, &why);
    ASSERT_TRUE(fig) << why.toStdString();
    const QString base = dir.filePath(QString::fromLatin1(info.key));
    ASSERT_EQ(dm::FigureExporter::renderTo(fig.get(), base + ".png", QSize(1000, 700), 96),
              dm::FigureExporter::Status::Ok);
    const QImage png(base + ".png");
    EXPECT_EQ(png.size(), QSize(1000, 700));
    EXPECT_GE(foregroundFraction(png), 0.02);
    int curves = 0;
    for (const QString& id : fig->curveIds()) {
      const QwtPlotCurve* c = fig->curve(id);
      if (c->dataSize() == 0) continue;
      ++curves;
      EXPECT_GE(pixelsNear(png, c->pen().color()), 15) << "curve " << id.toStdString() << " not visible";
    }
    EXPECT_GE(curves, 1);
    EXPECT_FALSE(fig->footer().text().isEmpty()) << "caption block";

    ASSERT_EQ(dm::FigureExporter::renderTo(fig.get(), base + ".svg", QSize(1000, 700), 96),
              dm::FigureExporter::Status::Ok);
    QFile svg(base + ".svg");
    ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&svg);
    int paths = 0;
    while (!xml.atEnd())
      if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("path")) ++paths;
    EXPECT_FALSE(xml.hasError()) << xml.errorString().toStdString();
    EXPECT_GT(paths, 0);

    ASSERT_EQ(dm::FigureExporter::renderTo(fig.get(), base + ".pdf", QSize(1000, 700), 96),
              dm::FigureExporter::Status::Ok);
    EXPECT_EQ(pdfPages(base + ".pdf"), 1);
  }
}

TEST(StandardFigures, RegressionNeedsThreeBlowsWithRd) {
  QString why;
  EXPECT_EQ(dm::makeStandardFigure(dm::StandardFigure::Regression, {&f60()}, dm::units::System::SI, &why), nullptr);
  EXPECT_TRUE(why.contains(QStringLiteral("three"))) << why.toStdString();
  EXPECT_THROW((void)dm::makeStandardFigure(dm::StandardFigure::Record, {}, dm::units::System::SI),
               std::invalid_argument);
}

TEST(StandardFigures, UsUnitsOnTheAxes) {
  auto fig = dm::makeStandardFigure(dm::StandardFigure::ForceMatch, {&f60()}, dm::units::System::US);
  EXPECT_TRUE(fig->axisTitle(QwtPlot::yLeft).text().contains(QStringLiteral("kip")));
  // The computed force curve is the engine's array in kip.
  const QwtPlotCurve* c = fig->curve(QStringLiteral("computed"));
  ASSERT_TRUE(c);
  EXPECT_NEAR(c->sample(10).y(), f60().signals.computedForce_N(10) / dm::units::kip, 1e-9);
  auto res = dm::makeStandardFigure(dm::StandardFigure::Resistance, {&f60()}, dm::units::System::US);
  EXPECT_TRUE(res->axisTitle(QwtPlot::yLeft).text().contains(QStringLiteral("ft")));
}

TEST(ReportDocument, PdfHasTheExpectedPagesAndTheCapacity) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("report.pdf"));
  dm::ReportDocument doc({&f60()}, dm::units::System::SI);
  ASSERT_EQ(doc.renderPdf(path), dm::ReportDocument::Status::Ok);
  // Text pages plus 8 single-blow figures, two per page (capacity by blow and regression need a project).
  EXPECT_GE(doc.pageCount(), 1 + 4);
  EXPECT_EQ(pdfPages(path), doc.pageCount());
  const QString info = run(QStringLiteral("pdfinfo"), {path});
  ASSERT_FALSE(info.isEmpty()) << "pdfinfo (poppler-utils) is needed";
  EXPECT_TRUE(info.contains(QRegularExpression(QStringLiteral("Pages:\\s+%1\\b").arg(doc.pageCount()))))
      << info.toStdString();
  const QString text = run(QStringLiteral("pdftotext"), {path, QStringLiteral("-")});
  const QString capacity = QStringLiteral("%1 kN").arg(f60().match.solution.capacity() / dm::units::kN, 0, 'f', 1);
  EXPECT_TRUE(text.contains(capacity)) << "capacity " << capacity.toStdString() << " not in the report text";
  EXPECT_TRUE(text.contains(QStringLiteral("R_d")));
  EXPECT_TRUE(text.contains(QStringLiteral("Phase III")));
  // US report: the capacity in kip.
  dm::ReportDocument us({&f60()}, dm::units::System::US);
  ASSERT_EQ(us.renderPdf(path), dm::ReportDocument::Status::Ok);
  const QString usText = run(QStringLiteral("pdftotext"), {path, QStringLiteral("-")});
  EXPECT_TRUE(
      usText.contains(QStringLiteral("%1 kip").arg(f60().match.solution.capacity() / dm::units::kip, 0, 'f', 1)));
  // A project report has a section per blow and the two project figures.
  const auto blows = projectPointers();
  dm::ReportDocument projectDoc(blows, dm::units::System::SI);
  ASSERT_EQ(projectDoc.renderPdf(path), dm::ReportDocument::Status::Ok);
  EXPECT_EQ(pdfPages(path), projectDoc.pageCount());
  EXPECT_GT(projectDoc.pageCount(), doc.pageCount());
  // Errors: nothing to report, unwritable path.
  dm::ReportDocument empty(std::vector<const dm::BlowReportData*>{});
  EXPECT_EQ(empty.renderPdf(path), dm::ReportDocument::Status::NoBlows);
  EXPECT_EQ(doc.renderPdf(QStringLiteral("/nonexistent-dir/x.pdf")), dm::ReportDocument::Status::WriteFailed);
}

//! A record whose strain gauges both read 18 % high, matched by the thesis routine: proportionality fails.
const dm::BlowReportData& miscalibrated() {
  static const dm::BlowReportData d = [] {
    dm::MatchRequest req;
    req.method = dm::MatchMethod::Thesis;
    const char* path = "data/faults/strain_calibration_both_conc16.csv";
    return dm::prepareBlowReport(dm::RecordReader().readFile(source(path).toStdString()), path, req, std::nullopt,
                                 "2026-01-01");
  }();
  return d;
}

// Issue #15: each blow's first report page has the blow's data-quality table (every check with status,
// value and limit as the dock and `check` word them, and the overall status) and the standard PDA
// quantities in the report's units.
TEST(ReportDocument, EachBlowsPageHasItsDataQualityTableAndPdaQuantities) {
  QTemporaryDir dir;
  const QString path = dir.filePath(QStringLiteral("blows.pdf"));
  const std::vector<const dm::BlowReportData*> blows{&f60(), &miscalibrated()};
  ASSERT_EQ(f60().quality.overall(), dm::QualityStatus::Pass);
  ASSERT_EQ(miscalibrated().quality.overall(), dm::QualityStatus::Fail);
  for (const dm::units::System system : {dm::units::System::SI, dm::units::System::US}) {
    const bool us = system == dm::units::System::US;
    SCOPED_TRACE(us ? "US" : "SI");
    dm::ReportDocument doc(blows, system);
    ASSERT_EQ(doc.renderPdf(path), dm::ReportDocument::Status::Ok);
    const QString text = run(QStringLiteral("pdftotext"), {path, QStringLiteral("-")});
    ASSERT_FALSE(text.isEmpty()) << "pdftotext (poppler-utils) is needed";
    // The first page of each blow: the pages that open with the title block, in blow order.
    QStringList first;
    for (const QString& page : text.split(QLatin1Char('\f')))
      if (page.contains(QStringLiteral("DeltaMatch report"))) first << page;
    ASSERT_EQ(first.size(), 2);
    for (std::size_t k = 0; k < blows.size(); ++k) {
      const dm::BlowReportData& d = *blows[k];
      const QString& page = first[static_cast<int>(k)];
      SCOPED_TRACE(d.recordPath);
      EXPECT_TRUE(page.contains(QString::fromStdString(d.recordPath)));
      EXPECT_TRUE(page.contains(QStringLiteral("Data quality")));
      EXPECT_TRUE(
          page.contains(QStringLiteral("Overall: %1").arg(QString::fromStdString(toString(d.quality.overall())))))
          << page.toStdString();
      ASSERT_EQ(d.quality.checks().size(), 12U);  // the blow's checks and ru_over_fmx, mobilization
      for (const dm::QualityCheck& c : d.quality.checks()) {
        EXPECT_TRUE(page.contains(QString::fromStdString(c.name))) << c.name;
        EXPECT_TRUE(page.contains(QString::fromStdString(dm::checkValueText(c))))
            << c.name << " " << dm::checkValueText(c);
        EXPECT_TRUE(page.contains(QString::fromStdString(dm::checkLimitText(c))))
            << c.name << " " << dm::checkLimitText(c);
      }
      // The PDA quantities, in kN/MPa/kJ or kip/ksi/kip-ft.
      const dm::PdaQuantities& q = d.pda;
      for (const char* name :
           {"FMX", "VMX", "DMX", "DFN", "EMX", "ETR", "CSX", "CSI", "CSB", "TSX", "BTA", "RSP", "RMX"})
        EXPECT_TRUE(page.contains(QString::fromLatin1(name))) << name;
      const QString fmx = us ? QStringLiteral("%1 kip").arg(q.fmx_N / dm::units::kip, 0, 'f', 1)
                             : QStringLiteral("%1 kN").arg(q.fmx_N / dm::units::kN, 0, 'f', 1);
      const QString csx = us ? QStringLiteral("%1 ksi").arg(q.csx_Pa / dm::units::ksi, 0, 'f', 2)
                             : QStringLiteral("%1 MPa").arg(q.csx_Pa / 1e6, 0, 'f', 1);
      const QString emx =
          us ? QStringLiteral("%1 kip\u00b7ft").arg(q.emx_J / (dm::units::kip * dm::units::ft), 0, 'f', 2)
             : QStringLiteral("%1 kJ").arg(q.emx_J / 1e3, 0, 'f', 2);
      const QString vmx = us ? QStringLiteral("%1 ft/s").arg(q.vmx_mps / dm::units::ft, 0, 'f', 2)
                             : QStringLiteral("%1 m/s").arg(q.vmx_mps, 0, 'f', 2);
      ASSERT_TRUE(q.rmx_N.has_value());
      const QString rmx = us ? QStringLiteral("%1 kip").arg(*q.rmx_N / dm::units::kip, 0, 'f', 1)
                             : QStringLiteral("%1 kN").arg(*q.rmx_N / dm::units::kN, 0, 'f', 1);
      for (const QString& v : {fmx, csx, emx, vmx, rmx}) EXPECT_TRUE(page.contains(v)) << v.toStdString();
    }
    // The failed check of the second blow is named in its overall line.
    EXPECT_TRUE(first[1].contains(QStringLiteral("Overall: fail (proportionality)"))) << first[1].toStdString();
  }
}

// Golden images at a fixed size and resolution (800 x 500 px, 96 dpi). The thesis routine is
// deterministic; the date in the caption is fixed.
TEST(StandardFigures, GoldenImages) {
  QTemporaryDir dir;
  dir.setAutoRemove(false);  // keeps actual/diff images of a failure
  for (const auto id : {dm::StandardFigure::Record, dm::StandardFigure::DeltaCurves, dm::StandardFigure::Resistance}) {
    const auto& info = dm::standardFigureInfo(id);
    SCOPED_TRACE(info.key);
    auto fig = dm::makeStandardFigure(id, {&f60()}, dm::units::System::SI);
    const QString png = dir.filePath(QString::fromLatin1(info.key) + ".png");
    ASSERT_EQ(dm::FigureExporter::renderTo(fig.get(), png, QSize(800, 500), 96), dm::FigureExporter::Status::Ok);
    const auto r = dm::test::compareToGolden(QImage(png), dm::test::goldenPath(QString::fromLatin1(info.key) + ".png"),
                                             dir.path());
    std::printf("golden %s: %s\n", info.key, qPrintable(r.message));
    EXPECT_TRUE(r.ok) << r.message.toStdString();
  }
}

}  // namespace

namespace {

// The golden comparison itself: a changed figure fails, with a count and a diff image.
TEST(ImageCompare, DetectsAChangedFigureAndWritesADiff) {
  if (qEnvironmentVariableIsSet("DM_UPDATE_GOLDEN")) GTEST_SKIP() << "updating golden images";
  QTemporaryDir dir;
  auto fig = dm::makeStandardFigure(dm::StandardFigure::Record, {&f60()}, dm::units::System::SI);
  const QString png = dir.filePath(QStringLiteral("record.png"));
  ASSERT_EQ(dm::FigureExporter::renderTo(fig.get(), png, QSize(800, 500), 96), dm::FigureExporter::Status::Ok);
  QImage changed(png);
  for (int y = 100; y < 160; ++y)
    for (int x = 100; x < 200; ++x) changed.setPixel(x, y, qRgb(0, 0, 0));  // 6000 px = 1.5 %
  const auto r = dm::test::compareToGolden(changed, dm::test::goldenPath(QStringLiteral("record.png")), dir.path());
  EXPECT_FALSE(r.ok);
  EXPECT_GE(r.mismatches, 5000);
  EXPECT_TRUE(QFile::exists(dir.filePath(QStringLiteral("record-diff.png")))) << r.message.toStdString();
  EXPECT_TRUE(r.message.contains(QStringLiteral("pixels differ")));
}

}  // namespace

namespace {

// Issue #15: the waves figure. WD + WU is the force and WD - WU is Z v, sample by sample (kN); the computed
// WU is the solution's (F computed - Z v)/2.
TEST(StandardFigures, WavesAddUpToTheForceAndDifferByZv) {
  const auto blows = projectPointers();
  const dm::BlowReportData& d = *blows.front();
  auto fig = dm::makeStandardFigure(dm::StandardFigure::Waves, blows, dm::units::System::SI);
  ASSERT_TRUE(fig);
  const QwtPlotCurve* wd = fig->curve(QStringLiteral("WD"));
  const QwtPlotCurve* wu = fig->curve(QStringLiteral("WU"));
  const QwtPlotCurve* wuc = fig->curve(QStringLiteral("WU_computed"));
  ASSERT_TRUE(wd && wu && wuc);
  ASSERT_EQ(wd->dataSize(), static_cast<size_t>(d.blow.size()));
  double worstSum = 0.0, worstDiff = 0.0;
  for (int i = 0; i < d.blow.size(); ++i) {
    const double f_kN = d.blow.force(i) / 1e3, zv_kN = d.blow.impedance_Nspm * d.blow.velocity(i) / 1e3;
    worstSum = std::max(worstSum, std::fabs(wd->sample(i).y() + wu->sample(i).y() - f_kN));
    worstDiff = std::max(worstDiff, std::fabs(wd->sample(i).y() - wu->sample(i).y() - zv_kN));
    EXPECT_NEAR(wd->sample(i).x(), d.blow.t(i) * 1e3, 1e-9);
  }
  EXPECT_LT(worstSum, 1e-9);
  EXPECT_LT(worstDiff, 1e-9);
  const dm::SolutionSignals& s = d.signals;
  ASSERT_EQ(wuc->dataSize(), static_cast<size_t>(s.t.size()));
  const int k = static_cast<int>(s.t.size()) / 2;
  EXPECT_NEAR(wuc->sample(k).y(), 0.5 * (s.computedForce_N(k) - s.measuredZv_N(k)) / 1e3, 1e-9);
}

}  // namespace
