#pragma once
//! \file MarkerDragger.h
//! Mouse dragging of markers on a QwtPlot canvas, as an object of its own (Qwt's CanvasPicker example):
//! one hit test, one press / move / release cycle and one hover cursor for the lines and bars of every view.

#include <functional>
#include <vector>

#include <qwt_interval.h>
#include <qwt_plot.h>
#include <QObject>
#include <QPointF>
#include <QString>
#include <Qt>

namespace dm {

//! An event filter on the canvas of a QwtPlot that lets the user drag the handles a view describes:
//! lines (a vertical line moved along x, a horizontal line along y) and bars (moved at their far end, along
//! x or y). The view tells the dragger where its handles are (setHandleSource(), asked at each press and
//! hover) and moves its own markers from the signals; the dragger changes nothing in the plot. Values are
//! plot coordinates of the handle's axis, mapped through the canvas maps (QwtScaleMap) of the plot's axes.
//! A left press without modifiers within tolerance() pixels of a handle starts a drag and is consumed (it
//! does not reach the zoomer behind); moves and the release of that drag are consumed too.
class MarkerDragger : public QObject {
  Q_OBJECT

 public:
  //! One draggable thing on the canvas.
  struct Handle {
    QString id;  //!< the view's name for it, passed back in the signals
    //! Qt::Horizontal: the value is on the x axis (a vertical line, a bar growing along x);
    //! Qt::Vertical: on the y axis (a horizontal line, a bar growing along y).
    Qt::Orientation along = Qt::Horizontal;
    double value = 0.0;  //!< the line, or the bar's far end, in plot coordinates of its axis
    //! A bar spans [origin, value] along its axis and \p across on the other one (plot coordinates);
    //! with an invalid \p across the handle is a line at value.
    QwtInterval across;
    double origin = 0.0;
    bool fixed = false;  //!< can be clicked (clicked()) but not moved
    //! Dragged values stay inside (plot coordinates); invalid: the scale currently shown.
    QwtInterval limits;
  };
  using HandleSource = std::function<std::vector<Handle>()>;

  //! Installs itself on \p plot's canvas (after the pickers there, so it sees the events first), turns on the
  //! canvas's mouse tracking (for the hover cursor) and is owned by \p plot. \p xAxis and \p yAxis are the
  //! plot's axes the handles' values refer to.
  explicit MarkerDragger(QwtPlot* plot, int xAxis = QwtPlot::xBottom, int yAxis = QwtPlot::yLeft);

  //! Where the handles are now; asked at each press and mouse move that is not a drag.
  void setHandleSource(HandleSource source);
  //! How far (pixels) from a line, or past a bar's end, a press still grabs it (default 6).
  void setTolerance(double tolerance_px);
  [[nodiscard]] double tolerance() const { return m_tolerancePx; }
  //! The canvas cursor away from the handles (default Qt::CrossCursor).
  void setIdleCursor(Qt::CursorShape shape);

  //! The nearest handle within tolerance of canvas point \p pos (pixels), or an empty string.
  [[nodiscard]] QString handleAt(const QPointF& pos) const;
  //! Id of the handle being dragged, empty when none.
  [[nodiscard]] const QString& draggedId() const { return m_dragged; }
  //! Ends a drag of \p id without dragFinished() (the view removed that handle); no-op otherwise.
  void cancel(const QString& id);

 Q_SIGNALS:
  //! The user grabbed handle \p id at \p value.
  void dragStarted(const QString& id, double value);
  //! The dragged handle is at \p value (plot coordinates, inside its limits).
  void dragged(const QString& id, double value);
  //! The user released handle \p id, grabbed at \p from, at \p to (equal when it was not moved).
  void dragFinished(const QString& id, double from, double to);
  //! The user pressed on a fixed handle.
  void clicked(const QString& id);

 protected:
  bool eventFilter(QObject* object, QEvent* event) override;

 private:
  //! Pixel distance of \p pos from \p handle, negative when it is too far to grab.
  [[nodiscard]] double distance(const Handle& handle, const QPointF& pos) const;
  [[nodiscard]] const Handle* nearest(const std::vector<Handle>& handles, const QPointF& pos) const;
  [[nodiscard]] int axisOf(Qt::Orientation along) const { return along == Qt::Horizontal ? m_xAxis : m_yAxis; }

  QwtPlot* m_plot;
  int m_xAxis;
  int m_yAxis;
  HandleSource m_source;
  double m_tolerancePx = 6.0;
  Qt::CursorShape m_idleCursor = Qt::CrossCursor;
  QString m_dragged;  //!< empty when no drag is under way
  Handle m_grabbed;   //!< the dragged handle as it was at the press
  double m_value = 0.0;
};

}  // namespace dm
