#include "widgets/ImportPlotPreview.h"

#include <algorithm>
#include <stdexcept>

#include <QHBoxLayout>
#include <QLabel>
#include <QPen>
#include <QVBoxLayout>

#include "record/RecordError.h"
#include "units/Units.h"
#include "widgets/EigenSeriesData.h"
#include "widgets/Palette.h"
#include "widgets/PlotView.h"

namespace dm {

namespace {

void clearCurves(PlotView* plot) {
  for (const QString& id : plot->curveIds()) plot->removeCurve(id);
}

}  // namespace

ImportPlotPreview::ImportPlotPreview(QWidget* parent)
    : QWidget(parent), m_force(new PlotView(this)), m_motion(new PlotView(this)), m_message(new QLabel(this)) {
  m_force->setObjectName(QStringLiteral("previewForce"));
  m_motion->setObjectName(QStringLiteral("previewMotion"));
  m_message->setObjectName(QStringLiteral("previewMessage"));
  m_message->setWordWrap(true);
  for (PlotView* p : {m_force, m_motion}) p->setMinimumHeight(150);
  auto* plots = new QHBoxLayout;
  plots->setContentsMargins(0, 0, 0, 0);
  plots->addWidget(m_force, 1);
  plots->addWidget(m_motion, 1);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(plots, 1);
  layout->addWidget(m_message);
  m_message->hide();
}

QString ImportPlotPreview::message() const { return m_message->text(); }

void ImportPlotPreview::clear() {
  clearCurves(m_force);
  clearCurves(m_motion);
  m_force->replot();
  m_motion->replot();
}

void ImportPlotPreview::showChannels(const QString& file, const CsvImportSpec& layout,
                                     const std::vector<Channel>& channels, double samplingRate_Hz) {
  clear();
  const auto say = [this](const QString& text) {
    m_message->setText(text);
    m_message->setVisible(!text.isEmpty());
  };
  if (file.isEmpty() || channels.empty()) {
    say(file.isEmpty() ? QString() : tr("Plot preview: give the force and motion columns a role."));
    return;
  }
  CsvImportSpec spec = layout;
  spec.columns.clear();
  for (const Channel& c : channels) spec.columns.push_back(c.mapping);
  std::vector<Eigen::VectorXd> values;
  try {
    values = readMappedColumns(file.toStdString(), spec, kPreviewRows);
  } catch (const std::exception& e) {  // RecordError for the file, invalid_argument for the layout
    say(tr("Plot preview: %1").arg(QString::fromStdString(e.what())));
    return;
  }
  Eigen::Index n = 0;
  const Eigen::VectorXd* time = nullptr;
  for (std::size_t k = 0; k < channels.size(); ++k) {
    n = std::max(n, values[k].size());
    if (channels[k].code == QStringLiteral("time")) time = &values[k];
  }
  if (n == 0) {
    say(tr("Plot preview: no data rows"));
    return;
  }
  Eigen::VectorXd x;
  double xScale = 1.0;
  if (time != nullptr) {
    x = *time;
    xScale = 1.0 / units::ms;
  } else if (samplingRate_Hz > 0.0) {
    x = Eigen::VectorXd::LinSpaced(n, 0.0, static_cast<double>(n - 1) / samplingRate_Hz);
    xScale = 1.0 / units::ms;
  } else {
    x = Eigen::VectorXd::LinSpaced(n, 1.0, static_cast<double>(n));
  }
  const bool inMs = time != nullptr || samplingRate_Hz > 0.0;
  bool velocity = false;
  for (std::size_t k = 0; k < channels.size(); ++k) {
    const QString& code = channels[k].code;
    if (code == QStringLiteral("time") || values[k].size() != n) continue;
    const int i = code.size() == 2 ? std::clamp(code.at(1).digitValue() - 1, 0, 3) : 0;
    if (code.startsWith('F')) {
      m_force->setCurve(code, code, new EigenSeriesData(x, values[k], {xScale, 0.0}, {1.0 / units::kN, 0.0}),
                        QPen(palette::kForceChannels[i], 1.4));
    } else {
      velocity = code.startsWith('V');
      m_motion->setCurve(code, code, new EigenSeriesData(x, values[k], {xScale, 0.0}, {1.0, 0.0}),
                         QPen(palette::kZvChannels[i], 1.4));
    }
  }
  const QString xName = inMs ? QStringLiteral("t") : tr("sample");
  const QString xUnit = inMs ? QStringLiteral("ms") : QString();
  m_force->setAxisQuantities(xName, xUnit, QStringLiteral("F"), QStringLiteral("kN"));
  m_motion->setAxisQuantities(xName, xUnit, velocity ? QStringLiteral("v") : QStringLiteral("a"),
                              velocity ? QStringLiteral("m/s") : QStringLiteral("m/s\u00B2"));
  m_force->rescale();
  m_motion->rescale();
  say(QString());
}

}  // namespace dm
