#pragma once
//! \file ResistanceBarChart.h
//! S0 and the maximum damping force of each soil element as horizontal bars along the pile (depth down),
//! with S0 bars that the engineer drags to a new value.

#include <vector>

#include <Eigen/Core>
#include <QRectF>
#include <QString>
#include <QVector>

#include "units/Units.h"
#include "widgets/PlotView.h"

namespace dm {

//! A PlotView with depth on the (inverted) left axis and force on the bottom axis. Each element's depth
//! range holds two bars: S0 above, max_t |D_i(t)| below; both carry their value. Locked elements are
//! hatched and cannot be dragged; the selected element is outlined. Dragging an S0 bar with the left
//! button previews the new length and, on release, emits ultimateEditRequested(); the chart never
//! changes its data itself (the owner applies the edit and calls setElements()). Zoom, pan and readout
//! are PlotView's, outside the S0 bars.
class ResistanceBarChart : public PlotView {
  Q_OBJECT

 public:
  //! An empty chart.
  explicit ResistanceBarChart(QWidget* parent = nullptr);
  ~ResistanceBarChart() override;

  //! Shows n elements: \p lowerDepth_m the lower end of each (ascending, the last is the toe at L), S0 and
  //! max damping force per element (N), the lock flags. Throws std::invalid_argument on size mismatch.
  void setElements(const Eigen::Ref<const Eigen::VectorXd>& lowerDepth_m,
                   const Eigen::Ref<const Eigen::VectorXd>& ultimate_N,
                   const Eigen::Ref<const Eigen::VectorXd>& maxDamping_N, const QVector<bool>& locked);
  //! Number of elements shown.
  [[nodiscard]] int elementCount() const { return static_cast<int>(m_bars.size()); }
  //! Shows force in kN or kip and depth in m or ft.
  void setUnitSystem(units::System system);
  [[nodiscard]] units::System unitSystem() const { return m_system; }
  //! Outlines element \p e (-1: none).
  void setSelectedElement(int e);
  [[nodiscard]] int selectedElement() const { return m_selected; }

  //! The S0 bar of element \p e in canvas pixels (also the drag handle); empty when out of range.
  [[nodiscard]] QRectF ultimateBarRect(int e) const;
  //! The damping bar of element \p e in canvas pixels; empty when out of range.
  [[nodiscard]] QRectF dampingBarRect(int e) const;
  //! Element whose S0 bar band contains canvas point \p pos (bar or up to a few pixels past its end), or -1.
  [[nodiscard]] int ultimateBarAt(const QPointF& pos) const;
  //! Force display unit per N in the current system (1/1000 for kN).
  [[nodiscard]] double forceScale() const;
  //! Depth display unit per m in the current system.
  [[nodiscard]] double depthScale() const;

 Q_SIGNALS:
  //! The user dropped the S0 bar of element \p e at \p ultimate_N (SI).
  void ultimateEditRequested(int e, double ultimate_N);
  //! The user clicked on element \p e's bars without dragging.
  void elementClicked(int e);

 protected:
  //! PlotView's handles and the S0 bars (locked ones fixed), for the marker dragger.
  [[nodiscard]] std::vector<MarkerDragger::Handle> dragHandles() const override;

 private:
  class BarsItem;
  struct Bar {
    double top_m = 0.0;
    double bottom_m = 0.0;
    double ultimate_N = 0.0;
    double damping_N = 0.0;
    bool locked = false;
  };

  void rescaleAxes(bool keepForceScale);
  //! The dragger's id of element \p e's S0 bar, and back (-1 for other ids).
  [[nodiscard]] static QString barId(int e);
  [[nodiscard]] int barOf(const QString& id) const;
  [[nodiscard]] double ultimateShown(int e) const;  //!< N, the drag preview for the dragged bar

  std::vector<Bar> m_bars;
  BarsItem* m_ultimateItem = nullptr;
  BarsItem* m_dampingItem = nullptr;
  units::System m_system = units::System::SI;
  int m_selected = -1;
  int m_dragging = -1;  //!< element whose S0 bar is being dragged
  bool m_dragMoved = false;
  double m_preview_N = 0.0;
  double m_forceMax = 0.0;  //!< upper end of the force axis, display units
};

}  // namespace dm
