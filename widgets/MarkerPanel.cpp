#include "widgets/MarkerPanel.h"

#include <algorithm>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include "widgets/ViewUnits.h"

namespace dm {

// Two lines: one line would widen the dock area by ~100 px and narrow the plots.
const QString MarkerPanel::kImpactLabel = QStringLiteral("Impact\n(record clock)");
const QString MarkerPanel::kTMaxLabel = QStringLiteral("t_m\n(after impact)");

namespace {

constexpr double kMsPerS = 1.0 / units::ms;

QDoubleSpinBox* entryBox(int decimals) {
  auto* box = new QDoubleSpinBox;
  box->setRange(-1e5, 1e5);  // ms or kN (kip): wide enough; a wider range widened the box and the dock
  box->setDecimals(decimals);
  box->setKeyboardTracking(false);  // one value when the user is done typing
  return box;
}

QWidget* entryRow(QDoubleSpinBox* box, QWidget* unit, QPushButton* reset) {
  auto* w = new QWidget;
  auto* h = new QHBoxLayout(w);
  h->setContentsMargins(0, 0, 0, 0);
  h->addWidget(box, 1);
  h->addWidget(unit);
  h->addWidget(reset);
  return w;
}

}  // namespace

MarkerPanel::MarkerPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  auto* markers = new QGroupBox(QStringLiteral("Markers"));
  auto* form = new QFormLayout(markers);
  // One time base, the plots': t = 0 at impact. Only the impact itself is given on the record's clock (it
  // defines that zero).
  m_impact = entryBox(4);
  m_impact->setToolTip(QStringLiteral("Impact on the record's own clock; it is t = 0 on the plots and for t_m"));
  m_precompression = entryBox(2);
  m_tMax = entryBox(4);
  m_tMax->setToolTip(QStringLiteral("Time of maximum velocity, measured from impact (t = 0 as on the plots)"));
  // "Auto", not "Reset to automatic": three long buttons made the dock area ~570 px wide and clipped them at
  // 1366 x 768 (issue #20 item 17); the tooltip says what they do.
  auto resetButton = [](const QString& what) {
    auto* b = new QPushButton(QStringLiteral("Auto"));
    b->setToolTip(QStringLiteral("Reset %1 to the automatically detected value").arg(what));
    return b;
  };
  m_resetImpact = resetButton(QStringLiteral("impact"));
  m_resetPrecompression = resetButton(QStringLiteral("S_p (precompression)"));
  m_resetTMax = resetButton(QStringLiteral("t_m"));
  m_precompressionUnit = new QLabel(ViewUnits(m_system).forceName);
  form->addRow(kImpactLabel, entryRow(m_impact, new QLabel(QStringLiteral("ms")), m_resetImpact));
  form->addRow(QStringLiteral("S_p"), entryRow(m_precompression, m_precompressionUnit, m_resetPrecompression));
  form->addRow(kTMaxLabel, entryRow(m_tMax, new QLabel(QStringLiteral("ms")), m_resetTMax));
  m_axis = new QComboBox;
  m_axis->addItem(QStringLiteral("t (ms)"));
  m_axis->addItem(QStringLiteral("t / (L/c)"));
  form->addRow(QStringLiteral("Time axis"), m_axis);
  layout->addWidget(markers);

  auto* channels = new QGroupBox(QStringLiteral("Channels"));
  m_channelBox = channels;
  m_channels = new QGridLayout(channels);
  layout->addWidget(channels);
  layout->addStretch(1);

  connect(m_impact, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double ms) { Q_EMIT impactEntered(ms / kMsPerS); });
  connect(m_precompression, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double v) { Q_EMIT precompressionEntered(v * ViewUnits(m_system).force); });
  connect(m_tMax, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double ms) { Q_EMIT tMaxEntered(ms / kMsPerS); });
  connect(m_resetImpact, &QPushButton::clicked, this, &MarkerPanel::resetImpact);
  connect(m_resetPrecompression, &QPushButton::clicked, this, &MarkerPanel::resetPrecompression);
  connect(m_resetTMax, &QPushButton::clicked, this, &MarkerPanel::resetTMax);
  connect(m_axis, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    Q_EMIT timeAxisChanged(i == 1 ? TraceView::TimeAxis::TravelTimes : TraceView::TimeAxis::Milliseconds);
  });
  setEnabled(false);
}

void MarkerPanel::setBlow(const BlowSignals& blow, const ConditioningParams& params, bool tMaxMoved) {
  const QSignalBlocker b1(m_impact), b2(m_precompression), b3(m_tMax);
  m_precompression_N = blow.precompression_N;
  m_impact->setValue(blow.impactTime_s * kMsPerS);
  m_precompression->setValue(blow.precompression_N / ViewUnits(m_system).force);
  m_tMax->setValue(blow.tMaxVelocity_s * kMsPerS);
  m_resetImpact->setEnabled(params.impactTime_s.has_value());
  m_resetPrecompression->setEnabled(params.precompression_N.has_value());
  m_resetTMax->setEnabled(tMaxMoved);
  setEnabled(true);
}

void MarkerPanel::setUnitSystem(units::System system) {
  if (system == m_system) return;
  m_system = system;
  const QSignalBlocker block(m_precompression);
  m_precompressionUnit->setText(ViewUnits(m_system).forceName);
  m_precompression->setValue(m_precompression_N / ViewUnits(m_system).force);
}

void MarkerPanel::setChannels(const TraceView& view, const ConditioningParams& params) {
  // deleteLater: this runs while a box of the old rows is still emitting (average -> recondition -> here).
  m_rows.clear();
  while (QLayoutItem* item = m_channels->takeAt(0)) {
    if (QWidget* w = item->widget()) {
      w->hide();
      w->deleteLater();
    }
    delete item;
  }
  m_channels->addWidget(new QLabel(QStringLiteral("<b>Channel</b>")), 0, 0);
  m_channels->addWidget(new QLabel(QStringLiteral("<b>Show</b>")), 0, 1);
  m_channels->addWidget(new QLabel(QStringLiteral("<b>Average</b>")), 0, 2);
  int force = 0;
  int motion = 0;
  for (const QString& id : view.channelIds()) {
    const bool isForce = id.startsWith(QLatin1Char('F'));
    const std::vector<bool>& on = isForce ? params.useForceChannel : params.useMotionChannel;
    const auto k = static_cast<std::size_t>(isForce ? force++ : motion++);
    Row r{id, new QCheckBox, new QCheckBox};
    r.show->setChecked(view.channelVisible(id));
    r.average->setChecked(on.empty() || k >= on.size() || on[k]);
    const int row = static_cast<int>(m_rows.size()) + 1;
    m_channels->addWidget(new QLabel(isForce ? id : QStringLiteral("Z\u00B7v%1").arg(k + 1)), row, 0);
    m_channels->addWidget(r.show, row, 1);
    m_channels->addWidget(r.average, row, 2);
    connect(r.show, &QCheckBox::toggled, this, [this, id](bool v) { Q_EMIT channelVisibilityChanged(id, v); });
    connect(r.average, &QCheckBox::toggled, this, [this] {
      updateLastAveraged();
      emitAveraging();
    });
    m_rows.push_back(r);
  }
  m_channelBox->setVisible(!m_rows.empty());
  updateLastAveraged();
}

QCheckBox* MarkerPanel::showBox(const QString& id) const {
  for (const Row& r : m_rows)
    if (r.id == id) return r.show;
  return nullptr;
}

QCheckBox* MarkerPanel::averageBox(const QString& id) const {
  for (const Row& r : m_rows)
    if (r.id == id) return r.average;
  return nullptr;
}

void MarkerPanel::updateLastAveraged() {
  for (const bool force : {true, false}) {
    int on = 0;
    for (const Row& r : m_rows)
      if (r.id.startsWith(QLatin1Char('F')) == force && r.average->isChecked()) ++on;
    for (const Row& r : m_rows)
      if (r.id.startsWith(QLatin1Char('F')) == force) r.average->setEnabled(!(on == 1 && r.average->isChecked()));
  }
}

void MarkerPanel::emitAveraging() {
  std::vector<bool> force;
  std::vector<bool> motion;
  for (const Row& r : m_rows) (r.id.startsWith(QLatin1Char('F')) ? force : motion).push_back(r.average->isChecked());
  Q_EMIT averagingChanged(force, motion);
}

}  // namespace dm
