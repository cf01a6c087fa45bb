#pragma once
//! \file MarkerPanel.h
//! Numeric entry of the blow markers (impact, S_p, t_m) with "Auto" (reset to automatic), the trace time axis
//! and the per-channel show / average switches.

#include <vector>

#include <QString>
#include <QStringList>
#include <QWidget>

#include "record/BlowSignals.h"
#include "record/Conditioning.h"
#include "units/Units.h"
#include "widgets/TraceView.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGridLayout;
class QLabel;
class QPushButton;

namespace dm {

//! Shows the markers of the blow in ms and S_p in kN or kip. Times are after impact (t = 0 at impact, as on
//! every plot) except the impact itself, which defines that zero and is given on the record's own clock; each
//! label says which; a value the user enters is emitted (never for values set by setBlow()). The channel rows have
//! a "show" and an "average" box; the last averaged channel of a kind cannot be switched off.
class MarkerPanel : public QWidget {
  Q_OBJECT

 public:
  //! Labels of the time rows, which name their time base.
  static const QString kImpactLabel;  //!< "Impact (record clock)"
  static const QString kTMaxLabel;    //!< "t_m (after impact)"

  //! An empty panel (disabled until setBlow()).
  explicit MarkerPanel(QWidget* parent = nullptr);

  //! Shows the markers of \p blow; the reset buttons are enabled where \p params (or \p tMaxMoved)
  //! holds a user value.
  void setBlow(const BlowSignals& blow, const ConditioningParams& params, bool tMaxMoved);
  //! One row per channel id of \p view (F1.., Zv1..), with its visibility and the switches in \p params.
  void setChannels(const TraceView& view, const ConditioningParams& params);
  //! Force unit of the S_p box.
  void setUnitSystem(units::System system);

  //! The entry boxes and buttons (tests drive them).
  [[nodiscard]] QDoubleSpinBox* impactBox() const { return m_impact; }
  [[nodiscard]] QDoubleSpinBox* precompressionBox() const { return m_precompression; }
  [[nodiscard]] QDoubleSpinBox* tMaxBox() const { return m_tMax; }
  [[nodiscard]] QPushButton* resetImpactButton() const { return m_resetImpact; }
  [[nodiscard]] QPushButton* resetPrecompressionButton() const { return m_resetPrecompression; }
  [[nodiscard]] QPushButton* resetTMaxButton() const { return m_resetTMax; }
  [[nodiscard]] QComboBox* timeAxisBox() const { return m_axis; }
  //! The "show" / "average" box of channel \p id, or nullptr.
  [[nodiscard]] QCheckBox* showBox(const QString& id) const;
  [[nodiscard]] QCheckBox* averageBox(const QString& id) const;

 Q_SIGNALS:
  //! Impact time entered, on the record's own axis (s).
  void impactEntered(double recordTime_s);
  //! S_p entered (N).
  void precompressionEntered(double precompression_N);
  //! t_m entered (s after impact).
  void tMaxEntered(double t_s);
  //! "Auto" (reset to automatic) pressed.
  void resetImpact();
  void resetPrecompression();
  void resetTMax();
  //! The time axis was switched.
  void timeAxisChanged(dm::TraceView::TimeAxis axis);
  //! A channel's "show" box changed.
  void channelVisibilityChanged(const QString& id, bool visible);
  //! The "average" boxes changed: one entry per force / motion channel.
  void averagingChanged(const std::vector<bool>& force, const std::vector<bool>& motion);

 private:
  struct Row {
    QString id;
    QCheckBox* show = nullptr;
    QCheckBox* average = nullptr;
  };
  void emitAveraging();
  void updateLastAveraged();

  QDoubleSpinBox* m_impact = nullptr;
  QDoubleSpinBox* m_precompression = nullptr;
  QDoubleSpinBox* m_tMax = nullptr;
  QPushButton* m_resetImpact = nullptr;
  QPushButton* m_resetPrecompression = nullptr;
  QPushButton* m_resetTMax = nullptr;
  QComboBox* m_axis = nullptr;
  QLabel* m_precompressionUnit = nullptr;
  QGridLayout* m_channels = nullptr;
  QWidget* m_channelBox = nullptr;
  std::vector<Row> m_rows;
  units::System m_system = units::System::SI;
  double m_precompression_N = 0.0;
};

}  // namespace dm
