#include "widgets/ImportPilePage.h"

#include <cmath>
#include <stdexcept>

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QVBoxLayout>

#include "widgets/DisplayQuantity.h"

namespace dm {

namespace {

constexpr DisplayQuantity kLength{1.0, "m", units::ft, "ft"};
constexpr DisplayQuantity kArea{1.0, "m^2", units::in2, "in^2"};
constexpr DisplayQuantity kModulus{1e9, "GPa", units::ksi, "ksi"};
constexpr DisplayQuantity kDensity{1.0, "kg/m^3", units::pcf, "lb/ft^3"};
constexpr DisplayQuantity kWaveSpeed{1.0, "m/s", units::ft, "ft/s"};

QString format(double v) { return QString::number(v, 'g', 12); }

}  // namespace

ImportPilePage::ImportPilePage(QWidget* parent)
    : ImportPage(parent),
      m_units(new QComboBox(this)),
      m_waveBox(new QComboBox(this)),
      m_name(new QLineEdit(this)),
      m_blow(new QLineEdit(this)),
      m_table(new QTableWidget(1, 4, this)) {
  setTitle(tr("Pile"));
  setSubTitle(
      tr("The pile below the gauges, top first: one row for a uniform pile, one row per segment for "
         "a spliced or non-uniform pile."));
  m_units->setObjectName(QStringLiteral("units"));
  m_units->addItem(tr("SI (m, m², GPa, kg/m³)"));
  m_units->addItem(tr("US customary (ft, in², ksi, lb/ft³)"));
  m_waveBox->setObjectName(QStringLiteral("waveInput"));
  m_waveBox->addItem(tr("density ρ"));
  m_waveBox->addItem(tr("wave speed c"));
  m_name->setObjectName(QStringLiteral("name"));
  m_blow->setObjectName(QStringLiteral("blow"));
  m_blow->setPlaceholderText(tr("several files: each file's name"));
  auto* form = new QFormLayout;
  form->addRow(tr("Units:"), m_units);
  form->addRow(tr("Give:"), m_waveBox);
  form->addRow(tr("Record name:"), m_name);
  form->addRow(tr("Blow id:"), m_blow);

  m_table->setObjectName(QStringLiteral("segments"));
  m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  m_table->verticalHeader()->setDefaultSectionSize(24);
  auto* add = new QPushButton(tr("Add segment"), this);
  auto* remove = new QPushButton(tr("Remove segment"), this);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(add);
  buttons->addWidget(remove);
  buttons->addStretch();

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(m_table, 1);
  layout->addLayout(buttons);
  addStatusLine(layout);
  relabel();

  connect(m_units, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int i) { setUnitSystem(i == 0 ? units::System::SI : units::System::US); });
  connect(m_waveBox, qOverload<int>(&QComboBox::currentIndexChanged), this,
          [this](int i) { setWaveInput(i == 0 ? WaveInput::Density : WaveInput::WaveSpeed); });
  connect(add, &QPushButton::clicked, this, [this] { setSegmentCount(segmentCount() + 1); });
  connect(remove, &QPushButton::clicked, this, [this] { setSegmentCount(segmentCount() - 1); });
}

void ImportPilePage::relabel() {
  const auto head = [this](const char* what, const DisplayQuantity& q) {
    return QStringLiteral("%1 (%2)").arg(tr(what), q.label(m_system));
  };
  m_table->setHorizontalHeaderLabels({head("Length", kLength), head("Area", kArea), head("E", kModulus),
                                      m_wave == WaveInput::Density ? head("ρ", kDensity) : head("c", kWaveSpeed)});
}

bool ImportPilePage::readSi(std::vector<std::array<double, 4>>& rows, QString* error) const {
  const DisplayQuantity* q[4] = {&kLength, &kArea, &kModulus, m_wave == WaveInput::Density ? &kDensity : &kWaveSpeed};
  rows.clear();
  for (int r = 0; r < m_table->rowCount(); ++r) {
    std::array<double, 4> v{};
    for (int c = 0; c < 4; ++c) {
      const auto* item = m_table->item(r, c);
      bool ok = false;
      const double x = item != nullptr ? item->text().trimmed().toDouble(&ok) : 0.0;
      if (!ok || !std::isfinite(x) || !(x > 0.0)) {
        if (error != nullptr)
          *error = tr("pile segment %1: %2 must be a positive number")
                       .arg(r + 1)
                       .arg(m_table->horizontalHeaderItem(c)->text());
        return false;
      }
      v[static_cast<std::size_t>(c)] = x * q[c]->factor(m_system);
    }
    rows.push_back(v);
  }
  return true;
}

void ImportPilePage::showSi(const std::vector<std::array<double, 4>>& rows) {
  const DisplayQuantity* q[4] = {&kLength, &kArea, &kModulus, m_wave == WaveInput::Density ? &kDensity : &kWaveSpeed};
  m_table->setRowCount(std::max(1, static_cast<int>(rows.size())));
  for (int r = 0; r < static_cast<int>(rows.size()); ++r)
    for (int c = 0; c < 4; ++c)
      m_table->setItem(r, c,
                       new QTableWidgetItem(format(rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)] /
                                                   q[c]->factor(m_system))));
}

void ImportPilePage::setUnitSystem(units::System system) {
  if (system == m_system) return;
  std::vector<std::array<double, 4>> rows;
  const bool complete = readSi(rows, nullptr);
  m_system = system;
  {
    const QSignalBlocker block(m_units);
    m_units->setCurrentIndex(system == units::System::SI ? 0 : 1);
  }
  relabel();
  if (complete) showSi(rows);  // incomplete entries stay as typed
}

void ImportPilePage::setWaveInput(WaveInput input) {
  if (input == m_wave) return;
  std::vector<std::array<double, 4>> rows;
  const bool complete = readSi(rows, nullptr);
  m_wave = input;
  {
    const QSignalBlocker block(m_waveBox);
    m_waveBox->setCurrentIndex(input == WaveInput::Density ? 0 : 1);
  }
  relabel();
  if (!complete) return;
  for (auto& r : rows) r[3] = input == WaveInput::Density ? r[2] / (r[3] * r[3]) : std::sqrt(r[2] / r[3]);  // c² = E/ρ
  showSi(rows);
}

void ImportPilePage::setSegmentCount(int count) { m_table->setRowCount(std::max(1, count)); }

int ImportPilePage::segmentCount() const { return m_table->rowCount(); }

void ImportPilePage::setSegment(int row, double length, double area, double modulus, double densityOrWaveSpeed) {
  if (row >= m_table->rowCount()) setSegmentCount(row + 1);
  const double v[4] = {length, area, modulus, densityOrWaveSpeed};
  for (int c = 0; c < 4; ++c) m_table->setItem(row, c, new QTableWidgetItem(format(v[c])));
}

void ImportPilePage::setNameAndBlow(const QString& name, const QString& blow) {
  m_name->setText(name);
  m_blow->setText(blow);
}

bool ImportPilePage::applyTo(CsvImportSpec& spec, QString* error) const {
  std::vector<std::array<double, 4>> rows;
  if (!readSi(rows, error)) return false;
  std::vector<PileSegment> segments;
  for (const auto& r : rows) {
    // The same arithmetic as the mapping JSON reader (rho = E / c^2), so equal entries give equal specs.
    const double density = m_wave == WaveInput::Density ? r[3] : r[2] / (r[3] * r[3]);
    segments.push_back({r[0], r[1], r[2], density});
  }
  try {
    spec.pile = PileModel(std::move(segments));
  } catch (const std::invalid_argument& e) {
    if (error != nullptr) *error = tr("pile: %1").arg(QString::fromStdString(e.what()));
    return false;
  }
  spec.name = m_name->text().trimmed().toStdString();
  spec.blow = m_blow->text().trimmed().toStdString();
  return true;
}

void ImportPilePage::load(const CsvImportSpec& spec) {
  std::vector<std::array<double, 4>> rows;
  for (const PileSegment& s : spec.pile.segments())
    rows.push_back({s.length_m, s.area_m2, s.modulus_Pa,
                    m_wave == WaveInput::Density ? s.density_kgpm3 : std::sqrt(s.modulus_Pa / s.density_kgpm3)});
  m_table->clearContents();
  showSi(rows);
  m_name->setText(QString::fromStdString(spec.name));
  m_blow->setText(QString::fromStdString(spec.blow));
}

}  // namespace dm
