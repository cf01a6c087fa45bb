#include "widgets/EffectsPanel.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFrame>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QToolButton>
#include <QVBoxLayout>

#include "widgets/InspectionSession.h"

namespace dm {

namespace {

enum class Shown { Lag, Gap, Depth, Force, Mass, Damping, Plain };

Shown shownAs(const EffectParameter& p) {
  if (p.unit == "s") return Shown::Lag;
  if (p.unit == "m") return p.depthFraction ? Shown::Depth : Shown::Gap;
  if (p.unit == "N") return Shown::Force;
  if (p.unit == "kg") return Shown::Mass;
  if (p.unit == "N s/m") return Shown::Damping;
  return Shown::Plain;
}

int decimalsOf(const EffectParameter& p, units::System system) {
  switch (shownAs(p)) {
    case Shown::Lag:
      return 3;  // 1 us: far below the sampling interval
    case Shown::Gap:
      return system == units::System::US ? 3 : 2;  // 0.001 in or 0.01 mm
    case Shown::Depth:
    case Shown::Force:
      return 2;
    case Shown::Mass:
      return 0;  // 1 kg or 1 lb: far below a plug's uncertainty
    case Shown::Damping:
      return 1;  // 0.1 kN s/m or 0.1 kip s/ft
    case Shown::Plain:
      break;
  }
  return 3;
}

//! A power of ten near a fiftieth of the range: 0.01 ms for tau, 0.1 mm for g, 0.01 for ratios.
double stepOf(double span) {
  if (!(span > 0.0)) return 0.01;
  return std::pow(10.0, std::floor(std::log10(span / 50.0)));
}

QString effectLabel(const EffectInfo& info) { return QString::fromStdString(info.name); }

}  // namespace

EffectsPanel::EffectsPanel(InspectionSession* session, QWidget* parent) : QWidget(parent), m_session(session) {
  if (m_session == nullptr) throw std::invalid_argument("EffectsPanel: no session");
  setObjectName(QStringLiteral("effectsPanel"));

  m_toggle = new QToolButton;
  m_toggle->setObjectName(QStringLiteral("effectsToggle"));
  m_toggle->setText(tr("Model effects"));
  m_toggle->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  m_toggle->setCheckable(true);
  // Closed until an effect is on: the thesis's model has none, and nine open rows squeezed the element table
  // to a single row at 1366 x 768 (issue #20, screen sizes).
  m_toggle->setChecked(false);
  m_toggle->setArrowType(Qt::RightArrow);
  m_toggle->setAutoRaise(true);
  m_toggle->setStyleSheet(QStringLiteral("QToolButton { font-weight: bold; border: none; }"));
  connect(m_toggle, &QToolButton::toggled, this, &EffectsPanel::setExpanded);
  // The active effects are listed in the editor's result panel ("Model effects"); the header only explains.
  auto* hint = new QLabel(tr("tick to add to the model; hover a name for its physics"));
  hint->setStyleSheet(QStringLiteral("color: #555"));
  hint->setWordWrap(true);

  auto* header = new QHBoxLayout;
  header->setContentsMargins(0, 0, 0, 0);
  header->addWidget(m_toggle);
  header->addWidget(hint, 1);

  m_body = new QFrame;
  auto* body = static_cast<QFrame*>(m_body);
  body->setFrameShape(QFrame::StyledPanel);
  auto* grid = new QGridLayout(m_body);
  grid->setContentsMargins(6, 4, 6, 4);
  grid->setVerticalSpacing(2);
  int r = 0;
  for (const EffectInfo& info : effectCatalogue()) {
    Row row;
    row.kind = info.kind;
    const QString description = QString::fromStdString(info.description);
    row.check = new QCheckBox(effectLabel(info));
    row.check->setObjectName(QStringLiteral("effect_") + effectLabel(info));
    row.check->setToolTip(description);
    grid->addWidget(row.check, r, 0);
    const std::size_t index = m_rows.size();
    connect(row.check, &QCheckBox::toggled, this, [this, index](bool on) { onToggled(index, on); });
    for (std::size_t k = 0; k < info.parameters.size(); ++k) {
      const EffectParameter& p = info.parameters[k];
      auto* spin = new QDoubleSpinBox;
      // The parameter's name inside the box ("tau 0.100 ms"): a label column of its own made the rows too
      // wide for the editor at 1366 x 768 (issue #20, screen sizes).
      spin->setPrefix(QString::fromStdString(p.name) + QLatin1Char(' '));
      spin->setObjectName(QStringLiteral("effect_%1_%2").arg(effectLabel(info), QString::fromStdString(p.name)));
      spin->setKeyboardTracking(false);  // typing commits on Enter or focus-out: one command per value
      spin->setDecimals(decimalsOf(p, m_system));
      spin->setToolTip(tr("%1\ntypical: %2").arg(description, QString::fromStdString(p.plausible)));
      // A row per parameter: two boxes side by side did not fit the editor's width at 1366 x 768.
      grid->addWidget(spin, r + static_cast<int>(k), 1);
      connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
              [this, index, k](double shown) { onValueChanged(index, k, shown); });
      row.spins.push_back(spin);
      row.values.push_back(0.0);
    }
    m_rows.push_back(std::move(row));
    r += std::max(1, static_cast<int>(info.parameters.size()));
  }
  grid->setColumnStretch(2, 1);

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(2);
  layout->addLayout(header);
  // Scrolled up and down when the editor is short (1366 x 768): the rows must not squeeze the element table.
  auto* scroll = new QScrollArea;
  scroll->setObjectName(QStringLiteral("effectsScroll"));
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setFrameShape(QFrame::NoFrame);
  scroll->setWidget(m_body);
  scroll->setMinimumWidth(m_body->minimumSizeHint().width());
  m_bodyScroll = scroll;
  layout->addWidget(scroll);
  m_bodyScroll->setVisible(false);

  connect(m_session, &InspectionSession::blowChanged, this, &EffectsPanel::onBlowChanged);
  connect(m_session, &InspectionSession::effectsChanged, this, &EffectsPanel::syncFromSession);
  onBlowChanged();
}

EffectsPanel::~EffectsPanel() = default;

double EffectsPanel::startValue(const EffectParameter& p, double length_m) {
  const double f = p.depthFraction ? length_m : 1.0;
  const double neutral = p.neutral * f;
  if (p.depthFraction) return neutral;
  const double lo = p.lower * f;
  const double hi = p.upper * f;
  const double far = (hi - neutral >= neutral - lo) ? hi : lo;
  return neutral + 0.2 * (far - neutral);
}

double EffectsPanel::displayFactor(const EffectParameter& p, units::System system) {
  const bool us = system == units::System::US;
  switch (shownAs(p)) {
    case Shown::Lag:
      return units::ms;
    case Shown::Gap:
      return us ? units::inch : 1e-3;  // toe_gap in inches in US mode, as every other length (issue #20)
    case Shown::Depth:
      return us ? units::ft : 1.0;
    case Shown::Force:
      return us ? units::kip : units::kN;
    case Shown::Mass:
      return us ? units::lbm : 1.0;
    case Shown::Damping:
      return us ? units::kipPerFtPerS : units::kN;  // kN s/m
    case Shown::Plain:
      break;
  }
  return 1.0;
}

QString EffectsPanel::displayUnit(const EffectParameter& p, units::System system) {
  const bool us = system == units::System::US;
  switch (shownAs(p)) {
    case Shown::Lag:
      return QStringLiteral("ms");
    case Shown::Gap:
      return us ? QStringLiteral("in") : QStringLiteral("mm");
    case Shown::Depth:
      return us ? QStringLiteral("ft") : QStringLiteral("m");
    case Shown::Force:
      return us ? QStringLiteral("kip") : QStringLiteral("kN");
    case Shown::Mass:
      return us ? QStringLiteral("lb") : QStringLiteral("kg");
    case Shown::Damping:
      return us ? QStringLiteral("kip s/ft") : QStringLiteral("kN s/m");
    case Shown::Plain:
      break;
  }
  return QString::fromStdString(p.unit);
}

void EffectsPanel::setUnitSystem(units::System system) {
  m_system = system;
  refreshSpins();
}

QCheckBox* EffectsPanel::checkBox(EffectKind kind) const { return rowOf(kind).check; }

QDoubleSpinBox* EffectsPanel::spinBox(EffectKind kind, int parameter) const {
  const Row& row = rowOf(kind);
  if (parameter < 0 || static_cast<std::size_t>(parameter) >= row.spins.size()) return nullptr;
  return row.spins[static_cast<std::size_t>(parameter)];
}

double EffectsPanel::value(EffectKind kind, int parameter) const {
  const Row& row = rowOf(kind);
  return row.values.at(static_cast<std::size_t>(parameter));
}

void EffectsPanel::setExpanded(bool expanded) {
  m_bodyScroll->setVisible(expanded);
  m_toggle->setArrowType(expanded ? Qt::DownArrow : Qt::RightArrow);
  if (m_toggle->isChecked() != expanded) m_toggle->setChecked(expanded);
}

bool EffectsPanel::isExpanded() const { return m_toggle->isChecked(); }

const EffectsPanel::Row& EffectsPanel::rowOf(EffectKind kind) const {
  for (const Row& row : m_rows)
    if (row.kind == kind) return row;
  throw std::invalid_argument("EffectsPanel: unknown effect");
}

double EffectsPanel::length() const { return m_session->hasBlow() ? m_session->model().pileLength() : 0.0; }

void EffectsPanel::onBlowChanged() {
  // A new blow starts without effects (InspectionSession::setBlow) and with the start values for its pile.
  const double L = length();
  for (Row& row : m_rows) {
    const EffectInfo& info = effectInfo(row.kind);
    for (std::size_t k = 0; k < row.values.size(); ++k) row.values[k] = startValue(info.parameters[k], L);
  }
  setEnabled(m_session->hasBlow());
  syncFromSession();
}

void EffectsPanel::syncFromSession() {
  const ModelEffects& active = m_session->effects();
  for (Row& row : m_rows) {
    bool on = false;
    for (const ModelEffect& e : active.effects()) {
      if (e.kind != row.kind) continue;
      on = true;
      if (e.values.size() == row.values.size()) row.values = e.values;
    }
    const QSignalBlocker block(row.check);
    row.check->setChecked(on);
  }
  if (!active.empty()) setExpanded(true);  // an effect in the model is shown with its values
  refreshSpins();
}

void EffectsPanel::refreshSpins() {
  const double L = length();
  for (Row& row : m_rows) {
    const EffectInfo& info = effectInfo(row.kind);
    Eigen::VectorXd lo, hi;
    info.bounds(L > 0.0 ? L : 1.0, lo, hi);
    for (std::size_t k = 0; k < row.spins.size(); ++k) {
      const EffectParameter& p = info.parameters[k];
      QDoubleSpinBox* spin = row.spins[k];
      const double f = displayFactor(p, m_system);
      spin->setDecimals(decimalsOf(p, m_system));
      const double scale = std::pow(10.0, spin->decimals());
      // Rounded inwards, so that every value the box can show converts to one inside the bounds.
      const auto kk = static_cast<Eigen::Index>(k);
      const double minShown = std::ceil(lo(kk) / f * scale - 1e-6) / scale;
      const double maxShown = std::floor(hi(kk) / f * scale + 1e-6) / scale;
      const QSignalBlocker block(spin);
      spin->setRange(minShown, maxShown);
      spin->setSingleStep(stepOf(maxShown - minShown));
      const QString unit = displayUnit(p, m_system);
      spin->setSuffix(unit.isEmpty() ? QString() : QStringLiteral(" ") + unit);
      spin->setValue(row.values[k] / f);
    }
  }
}

ModelEffects EffectsPanel::effectsFromRows() const {
  ModelEffects out;
  for (const Row& row : m_rows)
    if (row.check->isChecked()) out.add(ModelEffect{row.kind, row.values});
  return out;
}

void EffectsPanel::onToggled(std::size_t index, bool on) {
  const Row& row = m_rows[index];
  const QString name = QString::fromStdString(effectInfo(row.kind).name);
  const QString text = on ? tr("Add effect %1").arg(name) : tr("Remove effect %1").arg(name);
  if (!m_session->applyEffects(effectsFromRows(), text)) syncFromSession();  // refused: show the model's state
}

void EffectsPanel::onValueChanged(std::size_t index, std::size_t parameter, double shown) {
  Row& row = m_rows[index];
  const EffectInfo& info = effectInfo(row.kind);
  Eigen::VectorXd lo, hi;
  info.bounds(length(), lo, hi);
  const auto kk = static_cast<Eigen::Index>(parameter);
  // The display value times the exact unit factor; the clamp only absorbs the last bit of rounding at a bound.
  row.values[parameter] = std::clamp(shown * displayFactor(info.parameters[parameter], m_system), lo(kk), hi(kk));
  if (!row.check->isChecked()) return;  // the model does not change: nothing to undo
  const int key = static_cast<int>(4 * index + parameter);
  const QString text =
      tr("Set %1 of %2")
          .arg(QString::fromStdString(info.parameters[parameter].name), QString::fromStdString(info.name));
  if (!m_session->applyEffects(effectsFromRows(), text, key)) syncFromSession();
}

}  // namespace dm
