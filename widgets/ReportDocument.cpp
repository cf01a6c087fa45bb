#include "widgets/ReportDocument.h"

#include <cmath>
#include <memory>
#include <utility>

#include <qwt_plot_renderer.h>
#include <QAbstractTextDocumentLayout>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextDocument>

#include "match/SolutionReport.h"
#include "quality/QualityCheckText.h"
#include "record/ConditioningJson.h"
#include "statics/ResultsTable.h"
#include "units/DisplayUnit.h"
#include "widgets/StandardFigures.h"
#include "widgets/StatusLight.h"

namespace dm {

namespace {

constexpr int kDpi = 300;

//! Quantity formatting in the report's unit system.
struct Fmt {
  explicit Fmt(units::System s) : us(s == units::System::US) {}
  bool us;
  [[nodiscard]] QString force(double n, int digits = 1) const {
    return std::isfinite(n) ? QStringLiteral("%1 %2")
                                  .arg(n / (us ? units::kip : units::kN), 0, 'f', digits)
                                  .arg(us ? QStringLiteral("kip") : QStringLiteral("kN"))
                            : QStringLiteral("\u2014");
  }
  [[nodiscard]] QString forceUnit() const { return us ? QStringLiteral("kip") : QStringLiteral("kN"); }
  [[nodiscard]] QString forceNumber(double n, int digits = 1) const {
    return std::isfinite(n) ? QString::number(n / (us ? units::kip : units::kN), 'f', digits)
                            : QStringLiteral("\u2014");
  }
  [[nodiscard]] QString length(double m, int digits = 2) const {
    return QStringLiteral("%1 %2")
        .arg(m / (us ? units::ft : 1.0), 0, 'f', digits)
        .arg(us ? QStringLiteral("ft") : QStringLiteral("m"));
  }
  [[nodiscard]] QString small(double m, int digits = 2) const {
    return QStringLiteral("%1 %2")
        .arg(m / (us ? units::inch : 1e-3), 0, 'f', us ? digits + 1 : digits)
        .arg(us ? QStringLiteral("in") : QStringLiteral("mm"));
  }
  [[nodiscard]] QString dampingUnit() const {
    return us ? QStringLiteral("kip\u00b7s/ft") : QStringLiteral("kN\u00b7s/m");
  }
  //! The number only, for a table whose header carries dampingUnit(): in a cell, "16.51 kN\u00b7s/m" broke
  //! after the slash (Qt's rich text ignores "nowrap"), issue #20.
  [[nodiscard]] QString dampingNumber(double nspm) const {
    return QString::number(nspm / (us ? units::kipPerFtPerS : units::kN), 'f', 2);
  }
  [[nodiscard]] QString damping(double nspm) const {
    return QStringLiteral("%1 %2")
        .arg(nspm / (us ? units::kipPerFtPerS : units::kN), 0, 'f', 2)
        .arg(us ? QStringLiteral("kip\u00b7s/ft") : QStringLiteral("kN\u00b7s/m"));
  }
  [[nodiscard]] QString area(double m2) const {
    return us ? QStringLiteral("%1 in\u00b2").arg(m2 / units::in2, 0, 'f', 2)
              : QStringLiteral("%1 cm\u00b2").arg(m2 * 1e4, 0, 'f', 1);
  }
  [[nodiscard]] QString modulus(double pa) const {
    return us ? QStringLiteral("%1 ksi").arg(pa / units::ksi, 0, 'f', 0)
              : QStringLiteral("%1 GPa").arg(pa / 1e9, 0, 'f', 1);
  }
  [[nodiscard]] QString speed(double mps) const {
    return us ? QStringLiteral("%1 ft/s").arg(mps / units::ft, 0, 'f', 0)
              : QStringLiteral("%1 m/s").arg(mps, 0, 'f', 0);
  }
  [[nodiscard]] QString velocity(double mps) const {
    return QStringLiteral("%1 %2")
        .arg(mps / (us ? units::ft : 1.0), 0, 'f', 2)
        .arg(us ? QStringLiteral("ft/s") : QStringLiteral("m/s"));
  }
  //! The units of `deltamatch-cli check`: kJ or kip-ft, MPa or ksi.
  [[nodiscard]] QString energy(double j) const {
    return us ? QStringLiteral("%1 kip\u00b7ft").arg(j / (units::kip * units::ft), 0, 'f', 2)
              : QStringLiteral("%1 kJ").arg(j / 1e3, 0, 'f', 2);
  }
  [[nodiscard]] QString stress(double pa) const {
    return us ? QStringLiteral("%1 ksi").arg(pa / units::ksi, 0, 'f', 2)
              : QStringLiteral("%1 MPa").arg(pa / 1e6, 0, 'f', 1);
  }
  [[nodiscard]] static QString ms(double s, int digits = 2) {
    return QStringLiteral("%1 ms").arg(s / units::ms, 0, 'f', digits);
  }
};

QString row(const QString& a, const QString& b) {
  return QStringLiteral("<tr><td>%1</td><td align=\"right\" nowrap>%2</td></tr>").arg(a, b);
}
QString table(const QString& rows) {
  return QStringLiteral("<table border=\"1\" cellspacing=\"0\" cellpadding=\"3\" width=\"100%\">") + rows +
         QStringLiteral("</table>");
}
QString esc(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }

//! "fail" in the colour of the Data quality dock's light.
QString statusHtml(QualityStatus status, bool judged = true) {
  if (!judged) return QStringLiteral("<font color=\"%1\">not judged</font>").arg(palette::kGrey.name());
  return QStringLiteral("<font color=\"%1\"><b>%2</b></font>").arg(statusColor(status).name(), esc(toString(status)));
}

//! The blow's data-quality table (issue #15): every check with status, value and limit in the wording of the
//! dock and `check` (core QualityCheckText), the channels at fault and the check's sentence.
QString qualityHtml(const QualityReport& r) {
  const QualityStatus overall = r.overall();
  const std::string flagged = r.summary(overall);
  QString h = QStringLiteral(
                  "<h2>Data quality</h2><p>Overall: %1%2. Screened as deltamatch-cli check and the "
                  "Data quality dock do, with the blow's conditioning and the default limits; a value "
                  "passes when it lies within its limit.</p>")
                  .arg(statusHtml(overall), flagged.empty() ? QString() : QStringLiteral(" (%1)").arg(esc(flagged)));
  QString rows = QStringLiteral(
      "<thead><tr><th>check</th><th>status</th><th>value</th><th>limit</th><th align=\"left\">what it means</th></tr>"
      "</thead>");
  for (const QualityCheck& c : r.checks()) {
    QString name = esc(c.name);
    for (std::size_t i = 0; i < c.channels.size(); ++i)
      name += (i == 0 ? QStringLiteral(" (") : QStringLiteral(", ")) + esc(c.channels[i]);
    if (!c.channels.empty()) name += QLatin1Char(')');
    const bool judged = std::isfinite(c.value) || c.status != QualityStatus::Pass;
    rows +=
        QStringLiteral(
            "<tr><td>%1</td><td>%2</td><td align=\"right\" nowrap>%3</td><td align=\"right\" nowrap>%4</td>"
            "<td><small>%5</small></td></tr>")
            .arg(name, statusHtml(c.status, judged), esc(checkValueText(c)), esc(checkLimitText(c)), esc(c.message));
  }
  return h + QStringLiteral("<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\" width=\"100%\">") + rows +
         QStringLiteral("</table>");
}

//! The standard quantities of dynamic testing (PDA) of the blow, in the report's units.
QString pdaHtml(const PdaQuantities& q, const Fmt& f) {
  const QString none = QStringLiteral("\u2014");
  const auto optForce = [&](const std::optional<double>& v) { return v ? f.force(*v) : none; };
  QString rows = QStringLiteral("<tr><th>quantity</th><th>value</th><th align=\"left\">meaning</th></tr>");
  const auto add = [&](const char* name, const QString& value, const QString& meaning) {
    rows += QStringLiteral("<tr><td><b>%1</b></td><td align=\"right\" nowrap>%2</td><td>%3</td></tr>")
                .arg(QLatin1String(name), value, meaning);
  };
  add("FMX", f.force(q.fmx_N), QStringLiteral("max force at the gauges after impact (F + S_p)"));
  add("VMX", f.velocity(q.vmx_mps), QStringLiteral("max velocity"));
  add("DMX", f.small(q.dmx_m), QStringLiteral("max displacement"));
  add("DFN", f.small(q.dfn_m), QStringLiteral("displacement at the record end"));
  add("EMX", f.energy(q.emx_J), QStringLiteral("max transferred energy (\u222b F\u00b7v dt)"));
  add("ETR", q.etr ? QString::number(*q.etr, 'f', 2) : none,
      q.etr ? QStringLiteral("EMX / rated hammer energy") : QStringLiteral("EMX / rated hammer energy (not given)"));
  add("CSX", f.stress(q.csx_Pa), QStringLiteral("max compression stress at the gauges (FMX / A)"));
  add("CSI", f.stress(q.csi_Pa), QStringLiteral("max compression stress of a single strain gauge"));
  add("CSB", f.stress(q.csb_Pa), QStringLiteral("compression stress at the toe (without shaft resistance)"));
  add("TSX", f.stress(q.tsx_Pa), QStringLiteral("max tension stress along the pile"));
  add("BTA", QString::number(q.bta, 'f', 2),
      q.btaDepth_m ? QStringLiteral("integrity factor \u03b2 (1 = uniform), drop at %1 below the gauges")
                         .arg(f.length(*q.btaDepth_m))
                   : QStringLiteral("integrity factor \u03b2 (1 = uniform, no drop of WU before 2L/c)"));
  add("RSP", optForce(q.rsp_N), QStringLiteral("Case capacity at t_m (J_c = %1)").arg(q.caseDamping, 0, 'f', 2));
  add("RMX", optForce(q.rmx_N), QStringLiteral("max Case capacity (J_c = %1)").arg(q.caseDamping, 0, 'f', 2));
  return QStringLiteral(
             "<h2>Standard quantities (PDA)</h2>"
             "<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\" width=\"100%\">") +
         rows + QStringLiteral("</table>");
}

//! A value in the display unit of \p q (DisplayUnit) with its label; a dash where it does not apply.
QString shown(double si, units::Quantity q, units::System system, int digits) {
  if (!std::isfinite(si)) return QStringLiteral("\u2014");
  const units::DisplayUnit du = units::DisplayUnit::of(q);
  return QStringLiteral("%1 %2").arg(si / du.factor(system), 0, 'f', digits).arg(QString::fromLatin1(du.label(system)));
}

//! The standard results table (issue #18, item 4): per soil element and the shaft and toe totals.
QString resultsTableHtml(const BlowReportData& d, const Fmt& f, units::System system) {
  if (d.match.solution.soil.size() < 2) return {};
  ResultsTable t;
  try {
    t = resultsTableOf(d.match, d.blow);
  } catch (const std::invalid_argument&) {
    return {};
  }
  using units::Quantity;
  QString h = QStringLiteral("<h2>Results table</h2>");
  QString el = QStringLiteral(
      "<thead><tr><th>element</th><th>depth</th><th>R_u</th><th>force in pile at R_u</th><th>sum of R_u</th>"
      "<th>R_u per length</th><th>R_u per area</th><th>Smith J = d/R_u</th><th>quake</th></tr></thead>");
  const QString cell = QStringLiteral("<td align=\"right\" nowrap>%1</td>");
  for (const ResultsTable::Row& r : t.rows()) {
    el += QStringLiteral("<tr><td>%1</td>").arg(r.toe ? QStringLiteral("toe") : QString::number(r.index));
    el += cell.arg(f.length(r.depth_m)) + cell.arg(f.force(r.ultimate_N)) + cell.arg(f.force(r.pileForce_N)) +
          cell.arg(f.force(r.runningSum_N)) + cell.arg(shown(r.perLength_Npm, Quantity::ForcePerLength, system, 1)) +
          cell.arg(shown(r.perArea_Pa, Quantity::SkinFriction, system, 1)) +
          cell.arg(shown(r.smithDamping_spm, Quantity::SmithDamping, system, 3)) + cell.arg(f.small(r.quake_m));
    el += QStringLiteral("</tr>");
  }
  h += QStringLiteral("<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\" width=\"100%\">") + el +
       QStringLiteral("</table>");
  const ResultsTable::Totals& s = t.totals();
  QString to;
  to += row(QStringLiteral("R_u = R_s + R_b"), f.force(s.ultimate_N));
  to += row(QStringLiteral("shaft R_s / toe R_b"), QStringLiteral("%1 / %2").arg(f.force(s.shaft_N), f.force(s.toe_N)));
  to += row(QStringLiteral("Smith damping J_s / J_t"),
            QStringLiteral("%1 / %2").arg(shown(s.smithShaft_spm, Quantity::SmithDamping, system, 3),
                                          shown(s.smithToe_spm, Quantity::SmithDamping, system, 3)));
  to += row(
      QStringLiteral("equivalent Case damping sum d / Z: shaft, toe, total"),
      QStringLiteral("%1, %2, %3").arg(s.caseShaft, 0, 'f', 3).arg(s.caseToe, 0, 'f', 3).arg(s.caseTotal, 0, 'f', 3));
  to += row(QStringLiteral("quakes Q_s / Q_t"),
            QStringLiteral("%1 / %2").arg(f.small(s.quakeShaft_m), f.small(s.quakeToe_m)));
  to += row(QStringLiteral("max / final top displacement"),
            QStringLiteral("%1 / %2").arg(f.small(s.maxDisplacement_m), f.small(s.finalDisplacement_m)));
  if (!d.match.upliftCurve.points.empty())
    to += row(QStringLiteral("uplift capacity (tension ratio %1)").arg(d.match.tensionRatio, 0, 'f', 2),
              f.force(d.match.upliftCurve.ultimate_N));
  return h + table(to);
}

//! Where and when the global maxima along the pile occur (PileExtrema).
QString extremaHtml(const BlowReportData& d, const Fmt& f) {
  const PileExtrema& x = d.match.extrema;
  if (x.empty()) return {};
  const auto at = [&](const PileExtrema::Peak& p, const QString& value) {
    return QStringLiteral("%1 at %2, t = %3").arg(value, f.length(p.depth_m), Fmt::ms(p.time_s));
  };
  QString ex;
  ex += row(QStringLiteral("max compression force / stress"),
            at(x.peakCompression(), f.force(x.peakCompression().value)) + QStringLiteral("; ") +
                at(x.peakCompressionStress(), f.stress(x.peakCompressionStress().value)));
  ex += row(QStringLiteral("max tension force / stress"),
            at(x.peakTension(), f.force(x.peakTension().value)) + QStringLiteral("; ") +
                at(x.peakTensionStress(), f.stress(x.peakTensionStress().value)));
  ex += row(QStringLiteral("max velocity"), at(x.peakVelocity(), f.velocity(x.peakVelocity().value)));
  ex += row(QStringLiteral("max displacement"), at(x.peakDisplacement(), f.small(x.peakDisplacement().value)));
  ex += row(QStringLiteral("max transferred energy"), at(x.peakEnergy(), f.energy(x.peakEnergy().value)));
  return QStringLiteral("<h2>Extrema along the pile over the blow</h2>") + table(ex);
}

//! Site, pile, test date, operator, hammer and instrument as the title block's table; empty when none is given.
QString siteHtml(const SiteInfo& site) {
  QString rows;
  const auto add = [&](const char* label, const std::string& value) {
    if (!value.empty())
      rows +=
          QStringLiteral("<tr><td width=\"30%\">%1</td><td><b>%2</b></td></tr>").arg(QLatin1String(label), esc(value));
  };
  add("site", site.site);
  add("pile", site.pile);
  add("test date", site.testDate);
  add("operator", site.operatorName);
  add("hammer", site.hammer);
  add("gauges and instrument", site.instrument);
  return rows.isEmpty() ? QString() : table(rows);
}

//! Free text as paragraphs (line breaks kept), escaped.
QString notesHtml(const std::string& notes) {
  return QStringLiteral("<p>%1</p>").arg(esc(notes).replace(QLatin1Char('\n'), QStringLiteral("<br/>")));
}

//! \p inProject: a blow's part of the project report, under its own heading; the project's one title block
//! (with the site data) comes before it.
QString blowHtml(const BlowReportData& d, const Fmt& f, bool first, bool inProject = false) {
  const Solution& s = d.match.solution;
  const BlowSignals& b = d.blow;
  QString h;
  h += first ? QString() : QStringLiteral("<p style=\"page-break-before: always\"></p>");
  if (inProject)
    h += QStringLiteral("<h1>Blow %1 &mdash; %2</h1><p>record %3</p>")
             .arg(esc(d.record.blow), esc(d.record.name.empty() ? d.recordPath : d.record.name), esc(d.recordPath));
  else
    h += QStringLiteral(
             "<h1>DeltaMatch report</h1><p><b>%1</b> &mdash; blow %2<br/>record %3<br/>analysed %4 with "
             "DeltaMatch 0.1.0 (Rausche 1970)</p>")
             .arg(esc(d.record.name.empty() ? d.recordPath : d.record.name), esc(d.record.blow), esc(d.recordPath),
                  esc(d.date)) +
         siteHtml(d.site);
  if (!d.notes.empty()) h += QStringLiteral("<h2>Blow notes</h2>") + notesHtml(d.notes);

  // Issue #15: is the record fit to match, and the field quantities, first on the blow's page.
  h += qualityHtml(d.quality);
  h += pdaHtml(d.pda, f);

  h += QStringLiteral("<h2>Pile and record</h2>");
  QString pr;
  pr += row(QStringLiteral("length below the gauges L"), f.length(b.pile.length()));
  const auto& seg = b.pile.segments();
  pr += row(QStringLiteral("segments"), QString::number(seg.size()));
  if (!seg.empty()) {
    pr += row(QStringLiteral("area A (top)"), f.area(seg.front().area_m2));
    pr += row(QStringLiteral("modulus E (top)"), f.modulus(seg.front().modulus_Pa));
    pr += row(QStringLiteral("wave speed c (top)"), f.speed(seg.front().waveSpeed()));
  }
  pr += row(QStringLiteral("impedance EA/c"), f.damping(b.impedance_Nspm));
  pr += row(QStringLiteral("2L/c"), Fmt::ms(b.twoLoverC()));
  pr += row(QStringLiteral("channels (force, motion)"),
            QStringLiteral("%1, %2").arg(d.record.force_N.size()).arg(d.record.motion.size()));
  pr += row(QStringLiteral("samples, sampling rate"),
            QStringLiteral("%1, %2 kHz").arg(d.record.sampleCount()).arg(d.record.samplingRate() / 1e3, 0, 'f', 1));
  h += table(pr);

  h += QStringLiteral("<h2>Conditioning</h2>");
  QString co;
  co += row(QStringLiteral("impact (record time axis)"), Fmt::ms(b.impactTime_s, 3));
  co += row(QStringLiteral("precompression S_p (App. B)"), f.force(b.precompression_N));
  co += row(QStringLiteral("t_m, time of maximum velocity"), Fmt::ms(b.tMaxVelocity_s, 3));
  co += row(QStringLiteral("force/velocity shift"), Fmt::ms(b.timeShift_s, 3));
  co += row(QStringLiteral("drift and calibration"),  // issue #15, 4; one wording with the CLI (core)
            esc(describeDriftCorrections(d.conditioning, b)));
  h += table(co);

  h += QStringLiteral("<h2>Method and settings</h2>");
  QString me;
  // The solution the report is for, as the Solutions dock names it (issue #20: the chosen solution, which
  // may be one edited by inspection, not only the last automatic run).
  const Solution& chosen = d.match.solution;
  if (!chosen.name.empty()) me += row(QStringLiteral("solution"), QStringLiteral("<b>%1</b>").arg(esc(chosen.name)));
  me += row(QStringLiteral("method"),
            chosen.method.empty() ? QString::fromLatin1(toString(d.match.method)) : esc(chosen.method));
  me += row(QStringLiteral("soil elements N"), QString::number(d.request.elements));
  if (d.match.method == MatchMethod::Auto) {
    me += row(QStringLiteral("optimizer"),
              QStringLiteral("bounded Levenberg\u2013Marquardt, %1 restarts, %2 iterations per start")
                  .arg(d.request.optimizer.restarts)
                  .arg(d.request.optimizer.maxIterations));
    me += row(QStringLiteral("capacity range tolerance"),
              QStringLiteral("%1 % RMS misfit").arg(100.0 * d.request.optimizer.rangeTolerance, 0, 'f', 0));
  }
  me += row(QStringLiteral("thesis routine"), QStringLiteral("at most %1 cycles per damping distribution, quake cap %2")
                                                  .arg(d.request.thesis.maxCycles)
                                                  .arg(f.small(d.request.thesis.quakeCap_m)));
  me += row(QStringLiteral("stopped"), esc(d.match.statusMessage));
  me += row(QStringLiteral("iterations, run time"),
            QStringLiteral("%1, %2 s").arg(d.match.iterations).arg(d.match.runtime_s, 0, 'f', 2));
  h += table(me);

  h += QStringLiteral("<h2>Result</h2>");
  QString re;
  re += row(QStringLiteral("<b>capacity R_o = S_o + S_p</b>"), QStringLiteral("<b>%1</b>").arg(f.force(s.capacity())));
  re += row(QStringLiteral("capacity range"),
            QStringLiteral("%1 \u2013 %2").arg(f.force(s.capacityRange_N[0]), f.force(s.capacityRange_N[1])));
  re += row(QStringLiteral("precompression S_p"), f.force(s.precompression_N));
  // The ranges are those of the dynamic shear (S_p excluded), like toe_range_N in the match JSON.
  re += row(QStringLiteral("toe shear S_n,0"),
            QStringLiteral("%1 (range %2 \u2013 %3)")
                .arg(f.force(s.toe()), f.force(s.toeRange_N[0]), f.force(s.toeRange_N[1])));
  re += row(QStringLiteral("shaft shear"),
            QStringLiteral("%1 (range %2 \u2013 %3)")
                .arg(f.force(s.shaft()), f.force(s.shaftRange_N[0]), f.force(s.shaftRange_N[1])));
  re += row(QStringLiteral("toe / shaft capacity (with their S_p shares)"),
            QStringLiteral("%1 / %2").arg(f.force(s.toeCapacity()), f.force(s.shaftCapacity())));
  re += row(QStringLiteral("max D (sum of the element maxima)"), f.force(s.maxDamping_N));
  re += row(QStringLiteral("match quality"), QString::number(s.quality.quality, 'f', 4));
  re += row(QStringLiteral("E1 / CR1, E2 / CR2, E3 / CR3 (A3.74)"),
            QStringLiteral("%1 / %2, %3 / %4, %5 / %6")
                .arg(f.force(s.quality.e1), f.force(s.quality.cr1), f.force(s.quality.e2), f.force(s.quality.cr2),
                     f.force(s.quality.e3), f.force(s.quality.cr3)));
  h += table(re);

  h += QStringLiteral("<h2>Resistance per element</h2>");
  QString el =
      QStringLiteral(
          "<thead><tr><th>element</th><th>depth</th><th>S0</th><th>quake</th><th>damping d (%1)</th>"
          "<th>max S</th><th>max D</th><th>max compression</th><th>max tension</th></tr></thead>")  // repeated per page
          .arg(f.dampingUnit());
  const SolutionSignals& sg = d.signals;
  for (int e = 0; e < s.soil.size(); ++e)
    el += QStringLiteral(
              "<tr><td>%1</td><td align=\"right\" nowrap>%2</td><td align=\"right\" nowrap>%3</td><td align=\"right\" "
              "nowrap>%4</td>"
              "<td align=\"right\" nowrap>%5</td><td align=\"right\" nowrap>%6</td><td align=\"right\" nowrap>%7</td>"
              "<td align=\"right\" nowrap>%8</td><td align=\"right\" nowrap>%9</td></tr>")
              .arg(e + 1)
              .arg(f.length(sg.elementDepth_m(e)), f.force(s.soil.ultimate_N(e)), f.small(s.soil.quake_m(e)),
                   f.dampingNumber(s.soil.damping_Nspm(e)), f.force(sg.maxStatic_N(e)), f.force(sg.maxDamping_N(e)),
                   f.force(sg.maxCompression_N(e)), f.force(sg.maxTension_N(e)));
  h += QStringLiteral("<table border=\"1\" cellspacing=\"0\" cellpadding=\"2\" width=\"100%\">") + el +
       QStringLiteral("</table>");

  h += resultsTableHtml(d, f, f.us ? units::System::US : units::System::SI);
  h += extremaHtml(d, f);

  h += QStringLiteral("<h2>Simplified methods (App. D) and Case</h2>");
  QString ph;
  const PhaseSummary& p = d.match.phases;
  ph += row(QStringLiteral("Phase I (D.1)"), f.force(p.phaseI_N));
  ph += row(QStringLiteral("Phase II (D.3)"), f.force(p.phaseII_N));
  ph += row(QStringLiteral("Phase IIA (D.13)"), f.force(p.phaseIIA_N));
  ph += row(QStringLiteral("Phase III shear S_o (D.24)"), f.force(p.phaseIII_shear_N));
  ph += row(QStringLiteral("Phase III max damping (D.25)"), f.force(p.phaseIII_maxDamping_N));
  ph += row(QStringLiteral("Case RSP (J_c = %1)").arg(d.request.caseDamping, 0, 'f', 2), f.force(p.caseRsp_N));
  h += table(ph);

  h += QStringLiteral("<h2>Correlation with a static load test (Ch. III.1)</h2>");
  if (d.correlation) {
    const CorrelationResult& c = *d.correlation;
    QString cr;
    cr += row(QStringLiteral("max dynamic top displacement max d_A"), f.small(c.maxDynamicDisplacement_m));
    cr += row(QStringLiteral("R_d (load test at max d_A)"),
              c.rd_N ? f.force(*c.rd_N) : QStringLiteral("outside the test"));
    cr += row(QStringLiteral("(3.4) bounds on max d_A"),
              QStringLiteral("%1 \u2013 %2 (%3)")
                  .arg(f.small(c.lowerDisplacement_m), f.small(c.upperDisplacement_m),
                       c.withinBounds() ? QStringLiteral("inside") : QStringLiteral("outside")));
    cr += row(QStringLiteral("load test at the bounds"),
              QStringLiteral("%1 \u2013 %2")
                  .arg(c.rdLower_N ? f.force(*c.rdLower_N) : QStringLiteral("\u2014"),
                       c.rdUpper_N ? f.force(*c.rdUpper_N) : QStringLiteral("\u2014")));
    h += table(cr);
  } else {
    h += QStringLiteral("<p>No field load test was given.</p>");
  }
  return h;
}

//! The project report's title block, notes and summary table (one row per blow, in the report's units).
QString projectHtml(const ProjectReportData& p, const Fmt& f) {
  QString h = QStringLiteral(
                  "<h1>DeltaMatch project report</h1><p><b>%1</b><br/>%2 blow(s) reported, analysed %3 with "
                  "DeltaMatch 0.1.0 (Rausche 1970)</p>")
                  .arg(p.name.empty() ? QStringLiteral("(unnamed project)") : esc(p.name))
                  .arg(p.blows.size())
                  .arg(esc(p.date));
  h += siteHtml(p.site);
  if (!p.notes.empty()) h += QStringLiteral("<h2>Project notes</h2>") + notesHtml(p.notes);
  h += QStringLiteral("<h2>Summary</h2>");
  // <thead>: the header row is repeated on every page the table runs onto.
  const QString u = f.forceUnit();
  QString rows = QStringLiteral(
                     "<thead><tr><th>blow</th><th>solution</th><th>method</th><th>capacity R_o (%1)</th>"
                     "<th>shaft (%1)</th><th>toe (%1)</th><th>MQ</th></tr></thead>")
                     .arg(u);
  for (std::size_t k = 0; k < p.blows.size(); ++k) {
    const BlowReportData& d = p.blows[k];
    const Solution& s = d.match.solution;
    const int index = k < p.blowIndex.size() ? p.blowIndex[k] + 1 : static_cast<int>(k) + 1;
    rows += QStringLiteral(
                "<tr><td>%1 (%2)</td><td>%3</td><td>%4</td><td align=\"right\" nowrap>%5</td><td align=\"right\" "
                "nowrap>%6</td>"
                "<td align=\"right\" nowrap>%7</td><td align=\"right\" nowrap>%8</td></tr>")
                .arg(index)
                .arg(esc(d.record.blow), esc(s.name),
                     s.method.empty() ? QString::fromLatin1(toString(d.match.method)) : esc(s.method),
                     f.forceNumber(s.capacity()), f.forceNumber(s.shaftCapacity()), f.forceNumber(s.toeCapacity()),
                     QString::number(s.quality.quality, 'f', 4));
  }
  h += QStringLiteral("<table border=\"1\" cellspacing=\"0\" cellpadding=\"3\" width=\"100%\">") + rows +
       QStringLiteral("</table>");
  h += QStringLiteral(
      "<p><small>Capacity R_o = S_o + S_p of each blow's chosen solution (the preferred one, else the last "
      "added), analysed again on the blow; shaft and toe with their shares of S_p; MQ the match quality "
      "(A3.74).</small></p>");
  if (!p.unmatched.empty()) {
    QStringList list;
    for (int i : p.unmatched) list << QString::number(i + 1);
    h += QStringLiteral("<p>Not reported (no solution): blow(s) %1.</p>").arg(list.join(QStringLiteral(", ")));
  }
  return h;
}

//! A PDF being written: the painter on it, the page rectangle and the pages so far.
struct PdfPages {
  QPdfWriter& pdf;
  QPainter& painter;
  QRectF page;
  int count = 0;
  void next() {
    if (count > 0) pdf.newPage();
    ++count;
  }
};

//! Lays \p html out for the PDF's resolution and draws it, cut into pages, from a new page.
void drawHtml(PdfPages& out, const QString& html) {
  QTextDocument doc;
  doc.documentLayout()->setPaintDevice(&out.pdf);
  QFont font(QStringLiteral("DejaVu Sans"));
  font.setPointSizeF(9.0);
  doc.setDefaultFont(font);
  doc.setDefaultStyleSheet(
      QStringLiteral("h1 { font-size: 16pt; } h2 { font-size: 11pt; margin-top: 10px; } "
                     "th { background-color: #e8e8e8; }"));
  doc.setHtml(html);
  doc.setPageSize(out.page.size());
  const int textPages = doc.pageCount();
  for (int i = 0; i < textPages; ++i) {
    out.next();
    out.painter.save();
    out.painter.translate(0, -i * out.page.height());
    doc.drawContents(&out.painter, QRectF(0, i * out.page.height(), out.page.width(), out.page.height()));
    out.painter.restore();
  }
}

//! Draws \p figures two per page, as vectors (QwtPlotRenderer on the PDF painter), from a new page.
void drawFigures(PdfPages& out, const std::vector<std::unique_ptr<PlotView>>& figures) {
  QwtPlotRenderer renderer;
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, true);
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasBackground, true);
  renderer.setLayoutFlag(QwtPlotRenderer::FrameWithScales, true);
  const double gap = 0.04 * out.page.height();
  const double h = 0.5 * (out.page.height() - gap);
  for (std::size_t i = 0; i < figures.size(); ++i) {
    if (i % 2 == 0) out.next();
    const QRectF rect(0, (i % 2 == 0) ? 0.0 : h + gap, out.page.width(), h);
    renderer.render(figures[i].get(), &out.painter, rect);
  }
}

//! The figures of one blow (those of several blows left out) or of the project (capacity by blow, regression).
std::vector<std::unique_ptr<PlotView>> figuresOf(const std::vector<const BlowReportData*>& blows, units::System system,
                                                 bool project) {
  std::vector<std::unique_ptr<PlotView>> figures;
  for (const StandardFigureInfo& info : standardFigures()) {
    const bool projectFigure = info.id == StandardFigure::CapacityByBlow || info.id == StandardFigure::Regression;
    if (projectFigure != project) continue;
    if (auto fig = makeStandardFigure(info.id, blows, system)) figures.push_back(std::move(fig));
  }
  return figures;
}

//! A4 portrait, 18 mm margins, at the report's resolution.
void setUpPdf(QPdfWriter& pdf, const QString& title) {
  pdf.setResolution(kDpi);
  pdf.setPageLayout(
      QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(18, 18, 18, 18), QPageLayout::Millimeter));
  pdf.setTitle(title);
  pdf.setCreator(QStringLiteral("DeltaMatch 0.1.0"));
}

}  // namespace

ReportDocument::ReportDocument(std::vector<const BlowReportData*> blows, units::System system)
    : m_blows(std::move(blows)), m_system(system) {}

QString ReportDocument::html() const {
  const Fmt f(m_system);
  QString h = QStringLiteral("<html><body>");
  if (m_project) h += projectHtml(*m_project, f);
  bool first = m_project == nullptr;
  for (const BlowReportData* d : m_blows) {
    if (!d) continue;
    h += blowHtml(*d, f, first, m_project != nullptr);
    first = false;
  }
  return h + QStringLiteral("</body></html>");
}

ReportDocument::Status ReportDocument::renderPdf(const QString& path) {
  if (m_project) return renderProjectPdf(path);
  m_pages = 0;
  if (m_blows.empty() || !m_blows.front()) return Status::NoBlows;
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return Status::WriteFailed;
  int pages = 0;
  {
    QPdfWriter pdf(&file);
    setUpPdf(pdf, QStringLiteral("DeltaMatch report"));
    QPainter painter(&pdf);
    PdfPages out{pdf, painter, QRectF(0, 0, pdf.width(), pdf.height())};
    drawHtml(out, html());
    std::vector<std::unique_ptr<PlotView>> figures;
    for (const StandardFigureInfo& info : standardFigures()) {
      if (info.id == StandardFigure::CapacityByBlow && m_blows.size() < 2) continue;  // one point says nothing
      auto fig = makeStandardFigure(info.id, m_blows, m_system);
      if (fig) figures.push_back(std::move(fig));
    }
    drawFigures(out, figures);
    painter.end();
    pages = out.count;
  }
  if (!file.commit()) return Status::WriteFailed;
  m_pages = pages;
  return Status::Ok;
}

ReportDocument::ReportDocument(const ProjectReportData& project, units::System system)
    : m_system(system), m_project(&project) {
  for (const BlowReportData& d : project.blows) m_blows.push_back(&d);
}

QString ReportDocument::projectPartHtml() const {
  return m_project ? QStringLiteral("<html><body>") + projectHtml(*m_project, Fmt(m_system)) +
                         QStringLiteral("</body></html>")
                   : QString();
}

QString ReportDocument::blowPartHtml(std::size_t k) const {
  if (k >= m_blows.size() || !m_blows[k]) return {};
  return QStringLiteral("<html><body>") + blowHtml(*m_blows[k], Fmt(m_system), true, m_project != nullptr) +
         QStringLiteral("</body></html>");
}

ReportDocument::Status ReportDocument::renderProjectPdf(const QString& path) {
  m_pages = 0;
  if (!m_project || m_blows.empty()) return Status::NoBlows;
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return Status::WriteFailed;
  int pages = 0;
  {
    QPdfWriter pdf(&file);
    setUpPdf(pdf, QStringLiteral("DeltaMatch project report"));
    QPainter painter(&pdf);
    PdfPages out{pdf, painter, QRectF(0, 0, pdf.width(), pdf.height())};
    drawHtml(out, projectPartHtml());
    drawFigures(out, figuresOf(m_blows, m_system, true));
    // Each blow as the single-blow report has it: its text from a new page, then its figures.
    for (std::size_t k = 0; k < m_blows.size(); ++k) {
      drawHtml(out, blowPartHtml(k));
      drawFigures(out, figuresOf({m_blows[k]}, m_system, false));
    }
    painter.end();
    pages = out.count;
  }
  if (!file.commit()) return Status::WriteFailed;
  m_pages = pages;
  return Status::Ok;
}

QString ReportDocument::statusText(Status status) {
  switch (status) {
    case Status::Ok:
      return QStringLiteral("ok");
    case Status::NoBlows:
      return QStringLiteral("no blows to report");
    case Status::WriteFailed:
      return QStringLiteral("the file could not be written");
  }
  return QStringLiteral("unknown status");
}

}  // namespace dm
