#include "widgets/DoctorView.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <qwt_plot_curve.h>
#include <qwt_text.h>
#include <QFont>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QResizeEvent>
#include <QSplitter>
#include <QStringList>
#include <QTabWidget>
#include <QTableView>
#include <QTextBrowser>
#include <QVBoxLayout>

#include "widgets/CandidateTableModel.h"
#include "widgets/DiagnoseRunner.h"
#include "widgets/EigenSeriesData.h"
#include "widgets/GapSummaryTable.h"
#include "widgets/Palette.h"
#include "widgets/PlotTitle.h"
#include "widgets/PlotView.h"
#include "widgets/ViewUnits.h"
#include "widgets/WindowZoneItem.h"

namespace dm {

namespace {

constexpr int kProgressSteps = 1000;

using Shared = std::shared_ptr<const Eigen::VectorXd>;

//! A member array of the shared diagnosis, sharing its ownership (no copy).
Shared member(const std::shared_ptr<const Diagnosis>& d, const Eigen::VectorXd Diagnosis::*field) {
  return Shared(d, &((*d).*field));
}

//! Tint of a window by what it means on the pile.
QColor regionColor(WindowRegion region) {
  switch (region) {
    case WindowRegion::Signals:
      return palette::kRegionSignals;
    case WindowRegion::Skin:
      return palette::kRegionSkin;
    case WindowRegion::Toe:
      return palette::kRegionToe;
    case WindowRegion::Unloading:
      return palette::kRegionUnloading;
  }
  return palette::kGuide;
}

QGroupBox* group(const QString& title, QWidget* content, QWidget* parent) {
  auto* box = new QGroupBox(title, parent);
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addWidget(content);
  return box;
}

}  // namespace

DoctorView::DoctorView(QWidget* parent) : QWidget(parent) {
  m_overlay = new PlotView(this);
  m_residual = new PlotView(this);
  setBoldTitle(*m_overlay, tr("Measured and computed top force"));
  setBoldTitle(*m_residual, tr("Residual: measured \u2212 computed force"));

  m_candidates = new CandidateTableModel(this);
  m_candidateView = new QTableView(this);
  m_candidateView->setModel(m_candidates);
  m_candidateView->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_candidateView->setSelectionMode(QAbstractItemView::SingleSelection);
  m_candidateView->setWordWrap(false);
  m_candidateView->verticalHeader()->setVisible(false);
  m_candidateView->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  // Every column fitted, the parameters too: stretched, they were squeezed to nothing in a narrow dock (the
  // table scrolls sideways instead).
  m_candidateView->horizontalHeader()->setStretchLastSection(true);
  m_summary = new GapSummaryTable(this);
  // Small minimum heights: docked at 1366 x 768 the result page has about 340 px; the tables scroll.
  m_summary->setMinimumHeight(70);
  m_candidateView->setMinimumHeight(70);
  m_overlay->setMinimumHeight(140);  // the two plots share the narrow view's page (about 340 px at 1366 x 768)
  m_residual->setMinimumHeight(140);
  m_explanation = new QTextBrowser(this);
  m_explanation->setOpenLinks(false);
  m_headline = new QLabel(this);
  m_headline->setWordWrap(true);
  m_headline->setTextFormat(Qt::RichText);

  m_runner = new DiagnoseRunner(this);
  m_diagnoseButton = new QPushButton(tr("Diagnose"), this);
  m_diagnoseButton->setToolTip(
      tr("Fit the base model, locate where it disagrees with the measurement and screen the effect catalogue"));
  m_cancelButton = new QPushButton(tr("Cancel"), this);
  m_adoptButton = new QPushButton(tr("Adopt as solution"), this);
  m_adoptButton->setObjectName(QStringLiteral("adoptButton"));
  m_adoptButton->setToolTip(tr("Add the doctor's refit (its soil with the chosen effects) to the blow's solutions"));
  m_progress = new QProgressBar(this);
  m_progress->setRange(0, kProgressSteps);
  m_progress->setValue(0);
  m_progress->setFormat(tr("not running"));
  m_progress->setTextVisible(true);

  // Buttons on one row and the progress under them: on one row they needed ~450 px, more than a docked view
  // gets at 1366 x 768.
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(m_diagnoseButton);
  buttons->addWidget(m_cancelButton);
  buttons->addWidget(m_adoptButton);
  buttons->addStretch(1);
  auto* controls = new QVBoxLayout;
  controls->addLayout(buttons);
  controls->addWidget(m_progress);

  auto* plots = new QSplitter(Qt::Vertical, this);
  plots->addWidget(m_overlay);
  plots->addWidget(m_residual);
  plots->setStretchFactor(0, 3);
  plots->setStretchFactor(1, 2);

  auto* tables = new QSplitter(Qt::Vertical, this);
  tables->addWidget(group(tr("Gap before and after"), m_summary, tables));
  m_candidatesGroup = group(tr("Candidate effects, ranked by score"), m_candidateView, tables);
  tables->addWidget(m_candidatesGroup);
  m_explanationGroup = group(tr("Explanation"), m_explanation, tables);
  tables->addWidget(m_explanationGroup);
  m_tables = tables;
  tables->setStretchFactor(0, 3);
  tables->setStretchFactor(1, 4);
  tables->setStretchFactor(2, 2);

  auto* side = new QWidget(this);
  auto* sideLayout = new QVBoxLayout(side);
  sideLayout->setContentsMargins(0, 0, 0, 0);
  sideLayout->addLayout(controls);
  sideLayout->addWidget(m_headline);
  sideLayout->addWidget(tables, 1);

  m_plots = plots;
  m_side = side;
  m_main = new QSplitter(Qt::Horizontal, this);
  m_main->setStretchFactor(0, 1);
  m_main->setStretchFactor(1, 1);
  m_tabs = new QTabWidget(this);
  m_tabs->setObjectName(QStringLiteral("doctorTabs"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(m_main);
  layout->addWidget(m_tabs);
  m_sideBySide = false;  // so that arrange() below moves the panes into the splitter
  arrange(true);

  connect(m_diagnoseButton, &QPushButton::clicked, this, [this] { startDiagnosis(); });
  connect(m_cancelButton, &QPushButton::clicked, this, &DoctorView::cancelDiagnosis);
  connect(m_adoptButton, &QPushButton::clicked, this, [this] {
    if (m_diagnosis && m_diagnosis->status == DiagnosisStatus::Completed) Q_EMIT adoptRequested(m_diagnosis);
  });
  connect(m_runner, &DiagnoseRunner::progressChanged, this, [this](double fraction, const QString& message) {
    m_progress->setValue(static_cast<int>(std::lround(std::clamp(fraction, 0.0, 1.0) * kProgressSteps)));
    m_progress->setFormat(message.isEmpty() ? QStringLiteral("%p%") : message + QStringLiteral(" (%p%)"));
  });
  connect(m_runner, &DiagnoseRunner::finished, this, &DoctorView::onFinished);
  connect(m_runner, &DiagnoseRunner::failed, this, [this](const QString& message) {
    m_runState = tr("Diagnosis failed: %1").arg(message);
    m_progress->setValue(0);
    m_progress->setFormat(tr("failed"));
    updateHeadline();
    updateButtons();
  });
  rebuildPlots();
  updateHeadline();
  updateButtons();
}

DoctorView::~DoctorView() = default;

void DoctorView::setBlow(const BlowSignals& blow) {
  if (m_runner->isRunning()) m_runner->cancel();
  m_blow = blow;
  m_hasBlow = true;
  ++m_blowSerial;
  m_runState.clear();
  m_progress->setValue(0);
  m_progress->setFormat(tr("not running"));
  setDiagnosis(nullptr);
}

void DoctorView::setDiagnosis(std::shared_ptr<const Diagnosis> diagnosis) {
  m_diagnosis = std::move(diagnosis);
  m_candidates->setDiagnosis(m_diagnosis);
  m_summary->setDiagnosis(m_diagnosis);
  showExplanation();
  // The chosen rows are the interesting ones: show the first of them.
  for (int row = 0; row < m_candidates->rowCount(); ++row)
    if (m_candidates->isChosen(row)) {
      m_candidateView->scrollTo(m_candidates->index(row, 0));
      break;
    }
  rebuildPlots();
  updateHeadline();
  updateButtons();
  if (m_diagnosis) Q_EMIT diagnosisShown();
}

void DoctorView::clear() { setDiagnosis(nullptr); }

bool DoctorView::startDiagnosis() {
  if (!m_hasBlow || m_runner->isRunning()) return false;
  if (!m_runner->start(m_blow, m_params)) return false;
  m_runSerial = m_blowSerial;
  m_runState = tr("Diagnosing\u2026 each candidate effect is added to the model and refitted.");
  m_progress->setValue(0);
  m_progress->setFormat(tr("starting (%p%)"));
  updateHeadline();
  updateButtons();
  return true;
}

void DoctorView::cancelDiagnosis() {
  if (!m_runner->isRunning()) return;
  m_runner->cancel();
  m_runState = tr("Cancelling\u2026");
  updateHeadline();
  updateButtons();
}

void DoctorView::onFinished() {
  const std::shared_ptr<const Diagnosis>& run = m_runner->lastRunDiagnosis();
  updateButtons();
  if (m_runSerial != m_blowSerial || !run) return;  // a run on a blow no longer shown
  if (run->status == DiagnosisStatus::Completed) {
    m_runState.clear();
    m_progress->setValue(kProgressSteps);
    m_progress->setFormat(tr("finished"));
    setDiagnosis(run);
    return;
  }
  m_progress->setFormat(tr("cancelled"));
  if (m_diagnosis) {
    m_runState = tr("Cancelled: the previous diagnosis is kept.");
    updateHeadline();
  } else {
    // Nothing shown yet: the partial result (at least the base model's fit) is better than nothing.
    m_runState = tr("Cancelled: partial result (%1 round(s) screened).").arg(run->rounds.size());
    setDiagnosis(run);
  }
}

void DoctorView::setUnitSystem(units::System system) {
  if (system == m_system) return;
  m_system = system;
  m_params.units = system;  // a new diagnosis explains in these units
  m_candidates->setUnitSystem(system);
  m_summary->setUnitSystem(system);
  showExplanation();
  rebuildPlots();
}

void DoctorView::showExplanation() {
  if (!m_diagnosis) {
    m_explanation->clear();
    return;
  }
  // Explained again in the view's units, so that the words agree with the tables (issue #20); a cancelled
  // run has only its one-line reason.
  DiagnoseParams p = m_params;
  p.units = m_system;
  m_explanation->setPlainText(QString::fromStdString(m_diagnosis->status == DiagnosisStatus::Cancelled
                                                         ? m_diagnosis->explanation
                                                         : explainDiagnosis(*m_diagnosis, p)));
}

std::vector<WindowZoneItem*> DoctorView::windowZones(const PlotView* plot) {
  std::vector<WindowZoneItem*> out;
  if (!plot) return out;
  for (QwtPlotItem* item : plot->itemList(QwtPlotItem::Rtti_PlotZone))
    if (auto* z = dynamic_cast<WindowZoneItem*>(item)) out.push_back(z);
  return out;
}

void DoctorView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  arrange(event->size().width() >= kSideBySideWidth_px);
}

void DoctorView::arrange(bool sideBySide) {
  if (sideBySide == m_sideBySide) return;
  m_sideBySide = sideBySide;
  if (sideBySide) {
    m_tabs->clear();  // removes the pages without deleting them
    m_tables->addWidget(m_candidatesGroup);
    m_tables->addWidget(m_explanationGroup);
    m_tables->setSizes({300, 400, 200});
    m_main->addWidget(m_plots);
    m_main->addWidget(m_side);
    // The tables need about 800 px to show their columns unclipped; the plots take the rest.
    m_main->setSizes({800, 800});
  } else {
    // The result first: it holds the Diagnose button, the headline and the tables.
    m_tabs->addTab(m_side, tr("Result"));
    m_tabs->addTab(m_candidatesGroup, tr("Candidates"));
    m_tabs->addTab(m_explanationGroup, tr("Explanation"));
    m_tabs->addTab(m_plots, tr("Force plots"));
  }
  m_main->setVisible(sideBySide);
  m_tabs->setVisible(!sideBySide);
  updateGeometry();  // the new minimum reaches the dock's scroll area, which sized the view for the old one
}

void DoctorView::rebuildPlots() {
  const ViewUnits u(m_system);
  m_overlay->setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("F"), u.forceName);
  m_residual->setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("residual"), u.forceName);
  for (PlotView* p : {m_overlay, m_residual}) {
    for (const QString& id : p->curveIds()) p->removeCurve(id);
    p->clearMarkers();
    for (WindowZoneItem* z : windowZones(p)) delete z;  // detaches itself
  }
  if (!m_diagnosis || m_diagnosis->t.size() == 0) {
    for (PlotView* p : {m_overlay, m_residual}) p->replot();
    return;
  }
  const std::shared_ptr<const Diagnosis>& d = m_diagnosis;
  const SeriesMap ms = ViewUnits::msMap();
  const SeriesMap f = u.forceMap();
  const Shared t = member(d, &Diagnosis::t);
  // Names only: the legends stay one line; the fitted values are in the headline and the table.
  QStringList names;
  for (const ModelEffect& e : d->chosen.effects()) names << QString::fromLatin1(toString(e.kind));
  const QString effects =
      names.isEmpty() ? tr("no effect added") : tr("with %1").arg(names.join(QStringLiteral(" + ")));
  m_overlay->setCurve(QStringLiteral("measured"), tr("F measured"),
                      new EigenSeriesData(t, member(d, &Diagnosis::measuredForce), ms, f), QPen(palette::kBlack, 2.0));
  m_overlay->setCurve(
      QStringLiteral("baseline"), tr("F computed, base model (MQ %1)").arg(d->baselineQuality(), 0, 'f', 4),
      new EigenSeriesData(t, member(d, &Diagnosis::baselineForce), ms, f), QPen(palette::kRed, 1.4, Qt::DashLine));
  m_overlay->setCurve(QStringLiteral("final"),
                      tr("F computed, %1 (MQ %2)").arg(effects).arg(d->finalQuality(), 0, 'f', 4),
                      new EigenSeriesData(t, member(d, &Diagnosis::finalForce), ms, f), QPen(palette::kForce, 1.4));
  if (d->measuredForce.size() == d->t.size() && d->baselineForce.size() == d->t.size() &&
      d->finalForce.size() == d->t.size()) {
    m_residual->setCurve(QStringLiteral("before"), tr("before (base model)"),
                         new EigenSeriesData(d->t, d->measuredForce - d->baselineForce, ms, f),
                         QPen(palette::kRed, 1.4, Qt::DashLine));
    m_residual->setCurve(QStringLiteral("after"), tr("after (%1)").arg(effects),
                         new EigenSeriesData(d->t, d->measuredForce - d->finalForce, ms, f),
                         QPen(palette::kForce, 1.4));
  }
  m_residual->setHorizontalMarker(QStringLiteral("zero"), 0.0, QString(), palette::kGuide);
  if (d->noiseLevel_N > 0.0) {
    // The threshold applies to the smoothed Error Delta curve; the raw residual may cross it in noise.
    m_residual->setHorizontalMarker(QStringLiteral("+threshold"), d->noiseLevel_N / u.force,
                                    tr("+threshold %1").arg(u.forceText(d->noiseLevel_N)), palette::kGuide,
                                    Qt::AlignTop | Qt::AlignRight);
    m_residual->setHorizontalMarker(QStringLiteral("-threshold"), -d->noiseLevel_N / u.force, tr("\u2212threshold"),
                                    palette::kGuide, Qt::AlignBottom | Qt::AlignRight);
  }
  if (m_hasBlow) {
    for (PlotView* p : {m_overlay, m_residual}) {
      p->setVerticalMarker(QStringLiteral("t_m"), m_blow.tMaxVelocity_s / units::ms, QStringLiteral("t_m"),
                           palette::kTMax, false, Qt::AlignBottom | Qt::AlignRight);
      p->setVerticalMarker(QStringLiteral("t_m+2L/c"), (m_blow.tMaxVelocity_s + m_blow.twoLoverC()) / units::ms,
                           QStringLiteral("t_m + 2L/c"), palette::kTwoL, false, Qt::AlignBottom | Qt::AlignRight);
    }
  }
  for (std::size_t w = 0; w < d->windows.size(); ++w) {
    const DisagreementWindow& win = d->windows[w];
    const QString tag = QStringLiteral("W%1").arg(w + 1);
    for (PlotView* p : {m_overlay, m_residual}) {
      auto* z = new WindowZoneItem(tag, windowCaption(win, m_system), regionColor(win.region));
      z->setInterval(win.from_s / units::ms, win.to_s / units::ms);
      z->setTitle(QString::fromStdString(win.meaning));
      z->attach(p);
    }
  }
  m_overlay->rescale();
  m_residual->rescale();
}

void DoctorView::updateHeadline() {
  QString html;
  if (m_diagnosis) {
    const Diagnosis& d = *m_diagnosis;
    const ViewUnits u(m_system);
    if (d.chosen.empty())
      html =
          tr("<b>No effect is significant:</b> the base model suffices (MQ %1).").arg(d.baselineQuality(), 0, 'f', 4);
    else
      html = tr("<b>Added: %1</b><br>MQ %2 \u2192 %3, gap reduced by %4 %; capacity %5 \u2192 %6.")
                 .arg(CandidateTableModel::effectsText(d.chosen, m_system).toHtmlEscaped())
                 .arg(d.baselineQuality(), 0, 'f', 4)
                 .arg(d.finalQuality(), 0, 'f', 4)
                 .arg(100.0 * d.gapReduction(), 0, 'f', 0)
                 .arg(u.forceText(d.baseline.capacity(), 0), u.forceText(d.final.capacity(), 0));
    if (d.status == DiagnosisStatus::Cancelled)
      html += tr("<br><i>The run was cancelled; the screening is incomplete.</i>");
  } else if (m_runState.isEmpty()) {
    html = m_hasBlow ? tr("Press <b>Diagnose</b> to find where the best match disagrees with the measurement.")
                     : tr("No blow to diagnose.");
  }
  if (!m_runState.isEmpty()) html += (html.isEmpty() ? QString() : QStringLiteral("<br>")) + m_runState.toHtmlEscaped();
  m_headline->setText(html);
}

void DoctorView::updateButtons() {
  const bool running = m_runner->isRunning();
  m_diagnoseButton->setEnabled(m_hasBlow && !running);
  m_cancelButton->setEnabled(running);
  // Only a complete diagnosis of the blow shown is a solution (a cancelled one stopped half way).
  m_adoptButton->setEnabled(!running && m_diagnosis && m_diagnosis->status == DiagnosisStatus::Completed);
}

}  // namespace dm
