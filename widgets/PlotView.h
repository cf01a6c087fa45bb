#pragma once
//! \file PlotView.h
//! The one QwtPlot wrapper used by every DeltaMatch plot: zoom, pan, readout, named markers, export.

#include <optional>
#include <vector>

#include <qwt_plot.h>
#include <QColor>
#include <QMap>
#include <QPen>
#include <QString>
#include <QStringList>

#include "widgets/MarkerDragger.h"

class QwtPlotCurve;
class QwtPlotMarker;
class QwtPlotPanner;
class QwtPlotPicker;
class QwtPlotZoomer;
class QPaintDevice;

namespace dm {

class EigenSeriesData;

//! A QwtPlot with the DeltaMatch interaction set:
//! - left drag: zoom to a rectangle; right click: back to the full view; Ctrl + right click: one zoom step back,
//!   Ctrl + Shift + right click: one step forward;
//! - middle drag: pan;
//! - a readout next to the cursor ("t = 12.3 ms, F = 456 kN") and cursorMoved();
//! - named vertical markers that the user can drag (markerMoved() while dragging, markerReleased() at the end)
//!   and named horizontal level markers, which can be made draggable too (markerDragger() reports them);
//! - a legend below the canvas and off-screen rendering (renderTo, exportTo).
//! Marker and cursor values are in the plot's display units (those the curves' EigenSeriesData maps produce).
class PlotView : public QwtPlot {
  Q_OBJECT

 public:
  //! Creates an empty plot with grid, legend, zoomer, panner and readout picker.
  explicit PlotView(QWidget* parent = nullptr);
  ~PlotView() override;

  //! Sets the axis titles ("t (ms)") and the names the readout uses for x and y.
  void setAxisQuantities(const QString& xName, const QString& xUnit, const QString& yName, const QString& yUnit);

  //! Adds curve \p id or replaces its data, title and pen. Takes ownership of \p series (must not be null).
  QwtPlotCurve* setCurve(const QString& id, const QString& title, EigenSeriesData* series, const QPen& pen);
  //! The curve with this id, or nullptr.
  [[nodiscard]] QwtPlotCurve* curve(const QString& id) const;
  //! Ids of the curves, sorted.
  [[nodiscard]] QStringList curveIds() const;
  //! Removes curve \p id (no-op when absent).
  void removeCurve(const QString& id);
  //! Makes the legend entries check boxes that show and hide their curves (curveToggled() reports a click).
  void setLegendToggles(bool on);
  //! Shows or hides curve \p id and ticks its legend entry accordingly; false for an unknown id.
  bool setCurveVisible(const QString& id, bool visible);

  //! Adds or updates a vertical marker at x (display units) with a text label.
  //! \p labelAlignment positions the label relative to the line (see QwtPlotMarker::setLabelAlignment);
  //! markers close to each other should use different alignments so their labels do not overlap.
  void setVerticalMarker(const QString& id, double x, const QString& label, const QColor& color, bool draggable = false,
                         Qt::Alignment labelAlignment = Qt::AlignTop | Qt::AlignRight);
  //! Adds or updates a horizontal level marker at y (display units).
  void setHorizontalMarker(const QString& id, double y, const QString& label, const QColor& color,
                           Qt::Alignment labelAlignment = Qt::AlignTop | Qt::AlignRight);
  //! True when a marker with this id exists.
  [[nodiscard]] bool hasMarker(const QString& id) const;
  //! Position of a marker: x for vertical, y for horizontal markers; empty when the id is unknown.
  [[nodiscard]] std::optional<double> markerValue(const QString& id) const;
  //! Moves a marker programmatically (no markerMoved() signal). Returns false when the id is unknown.
  bool setMarkerValue(const QString& id, double value);
  //! Whether the user may drag this marker (a vertical one along x, a horizontal one along y). Returns false
  //! when the id is unknown.
  bool setMarkerDraggable(const QString& id, bool draggable);
  //! Draws a marker's label along (Qt::Vertical) or across its line. Returns false when the id is unknown.
  bool setMarkerLabelOrientation(const QString& id, Qt::Orientation orientation);
  //! Ids of all markers, sorted.
  [[nodiscard]] QStringList markerIds() const;
  //! Removes marker \p id (no-op when absent).
  void removeMarker(const QString& id);
  //! Removes all markers.
  void clearMarkers();

  //! Autoscales both axes to the data, replots and makes this view the zoomer's base.
  void rescale();

  //! Shows a second time axis above the canvas in units of L/c ("t/(L/c)"), which follows every zoom and pan
  //! of the bottom axis. \p travelTime_x is L/c in the bottom axis's display units (ms on a time plot); 0, a
  //! negative or a non-finite value removes the axis. Every time plot calls this with its blow's L/c.
  void setTravelTimeAxis(double travelTime_x);
  //! L/c in display units of the top axis; 0 when it is not shown.
  [[nodiscard]] double travelTimeAxis() const { return m_travelTimeX; }

  //! The readout for a point in display units, e.g. "t = 12.35 ms, F = 1234.5 kN".
  [[nodiscard]] QString readoutText(const QPointF& point) const;

  //! Renders the whole plot (title, axes, canvas, legend) onto \p device with QwtPlotRenderer.
  void renderTo(QPaintDevice& device);

  //! The rectangle zoomer (left button).
  [[nodiscard]] QwtPlotZoomer* zoomer() const { return m_zoomer; }
  //! The panner (middle button).
  [[nodiscard]] QwtPlotPanner* panner() const { return m_panner; }
  //! The readout picker (tracks the cursor, shows readoutText()).
  [[nodiscard]] QwtPlotPicker* picker() const { return m_picker; }
  //! The canvas's marker dragger (left button on a draggable marker); its signals carry every drag,
  //! those of horizontal markers too.
  [[nodiscard]] MarkerDragger* markerDragger() const { return m_dragger; }

 Q_SIGNALS:
  //! A draggable vertical marker is being dragged; x in display units (horizontal ones: markerDragger()).
  void markerMoved(const QString& id, double x);
  //! The user released a dragged marker at x.
  void markerReleased(const QString& id, double x);
  //! The cursor moved over the canvas; point in display units.
  void cursorMoved(double x, double y);
  //! The user showed or hid curve \p id with its legend entry (setLegendToggles()).
  void curveToggled(const QString& id, bool visible);

 protected:
  //! What the marker dragger may grab: the draggable markers, sorted by id. Views with handles of their own
  //! (ResistanceBarChart's bars) add them.
  [[nodiscard]] virtual std::vector<MarkerDragger::Handle> dragHandles() const;

 private:
  struct Marker {
    QwtPlotMarker* item = nullptr;
    bool vertical = true;
    bool draggable = false;
  };

  QwtPlotMarker* ensureMarker(const QString& id, bool vertical);
  //! Ticks the legend entry of \p c as it is visible.
  void syncLegendEntry(QwtPlotCurve* c);
  //! Puts the top axis on the bottom axis's interval divided by L/c.
  void syncTravelTimeAxis();

  QMap<QString, QwtPlotCurve*> m_curves;
  QMap<QString, Marker> m_markers;
  QwtPlotZoomer* m_zoomer = nullptr;
  QwtPlotPanner* m_panner = nullptr;
  QwtPlotPicker* m_picker = nullptr;
  MarkerDragger* m_dragger = nullptr;
  QString m_xName;
  QString m_xUnit;
  QString m_yName;
  QString m_yUnit;
  bool m_legendToggles = false;  //!< setLegendToggles(true)
  bool m_syncingLegend = false;  //!< syncLegendEntry() is ticking an entry
  double m_travelTimeX = 0.0;    //!< L/c in x display units; 0: no top axis
};

}  // namespace dm
