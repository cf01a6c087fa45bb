#include <gtest/gtest.h>
#include <qwt_plot_curve.h>
#include <qwt_scale_map.h>
#include <qwt_text.h>
#include <QApplication>
#include <QMouseEvent>

#include "widgets/EigenSeriesData.h"
#include "widgets/PlotView.h"

namespace {

using dm::PlotView;

//! A shown, laid-out plot with one straight curve over x in [0, 10].
class PlotViewFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    m_view.setAxisQuantities("t", "ms", "F", "kN");
    m_view.setCurve(
        "line", "line",
        new dm::EigenSeriesData(Eigen::VectorXd::LinSpaced(11, 0.0, 10.0), Eigen::VectorXd::LinSpaced(11, -5.0, 5.0)),
        QPen(Qt::blue));
    m_view.resize(800, 500);
    m_view.show();
    QApplication::processEvents();
    m_view.rescale();
  }

  //! Canvas pixel of plot x (y in the middle of the canvas).
  QPointF pixelAt(double x) const {
    return {m_view.canvasMap(QwtPlot::xBottom).transform(x), m_view.canvas()->height() / 2.0};
  }
  void mouse(QEvent::Type type, const QPointF& pos, Qt::MouseButton button, Qt::MouseButtons buttons) {
    QMouseEvent event(type, pos, m_view.canvas()->mapToGlobal(pos.toPoint()), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(m_view.canvas(), &event);
  }
  void drag(const QPointF& from, const QPointF& to) {
    mouse(QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
    mouse(QEvent::MouseMove, (from + to) / 2.0, Qt::NoButton, Qt::LeftButton);
    mouse(QEvent::MouseMove, to, Qt::NoButton, Qt::LeftButton);
    mouse(QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
  }

  PlotView m_view;
};

TEST_F(PlotViewFixture, ReadoutNamesQuantitiesAndUnits) {
  EXPECT_EQ(m_view.readoutText(QPointF(12.5, -3.25)), QStringLiteral("t = 12.5 ms, F = -3.25 kN"));
  EXPECT_EQ(m_view.axisTitle(QwtPlot::xBottom).text(), QStringLiteral("t (ms)"));
}

// Issue #20: the cursor height on an axis of several quantities is a level in its unit, not "F, Z*v = ...".
TEST_F(PlotViewFixture, ReadoutOfASharedAxisNamesNoQuantity) {
  m_view.setAxisQuantities(QStringLiteral("t"), QStringLiteral("ms"), QStringLiteral("F, Z\u00B7v"),
                           QStringLiteral("kN"));
  EXPECT_EQ(m_view.readoutText(QPointF(12.5, -3.25)), QStringLiteral("t = 12.5 ms, -3.25 kN"));
  EXPECT_EQ(m_view.axisTitle(QwtPlot::yLeft).text(), QStringLiteral("F, Z\u00B7v (kN)"));
}

TEST_F(PlotViewFixture, RescaleCoversTheData) {
  const QwtScaleMap map = m_view.canvasMap(QwtPlot::xBottom);
  EXPECT_LE(map.s1(), 0.0);
  EXPECT_GE(map.s2(), 10.0);
  ASSERT_NE(m_view.curve("line"), nullptr);
  EXPECT_EQ(m_view.curve("line")->dataSize(), 11U);
  EXPECT_EQ(m_view.curve("nope"), nullptr);
}

TEST_F(PlotViewFixture, NamedMarkersKeepTheirValues) {
  m_view.setVerticalMarker("a", 2.0, "A", Qt::red);
  m_view.setHorizontalMarker("level", 1.5, "L", Qt::green);
  EXPECT_TRUE(m_view.hasMarker("a"));
  EXPECT_EQ(m_view.markerValue("a").value(), 2.0);
  EXPECT_EQ(m_view.markerValue("level").value(), 1.5);
  EXPECT_FALSE(m_view.markerValue("missing").has_value());
  EXPECT_TRUE(m_view.setMarkerValue("a", 3.0));
  EXPECT_EQ(m_view.markerValue("a").value(), 3.0);
  EXPECT_FALSE(m_view.setMarkerValue("missing", 1.0));
  EXPECT_EQ(m_view.markerIds(), QStringList({"a", "level"}));
  m_view.removeMarker("a");
  EXPECT_FALSE(m_view.hasMarker("a"));
  m_view.clearMarkers();
  EXPECT_TRUE(m_view.markerIds().isEmpty());
}

TEST_F(PlotViewFixture, DraggingAMarkerEmitsMovedAndReleased) {
  m_view.setVerticalMarker("m", 3.0, "m", Qt::red, true);
  int moves = 0;
  double lastMoved = -1.0;
  QString releasedId;
  double released = -1.0;
  QObject::connect(&m_view, &PlotView::markerMoved, [&](const QString& id, double x) {
    EXPECT_EQ(id, QStringLiteral("m"));
    ++moves;
    lastMoved = x;
  });
  QObject::connect(&m_view, &PlotView::markerReleased, [&](const QString& id, double x) {
    releasedId = id;
    released = x;
  });
  // Grab 2 px beside the line (within the pick distance) and drop it at x = 7.
  const QPointF from = pixelAt(3.0) + QPointF(2.0, 0.0);
  const QPointF to = pixelAt(7.0) + QPointF(2.0, 0.0);
  drag(from, to);
  const QwtScaleMap map = m_view.canvasMap(QwtPlot::xBottom);
  const double pixel = map.sDist() / map.pDist();  // plot units per pixel
  EXPECT_EQ(moves, 2);
  EXPECT_NEAR(lastMoved, 7.0, 3.0 * pixel);
  EXPECT_EQ(releasedId, QStringLiteral("m"));
  EXPECT_DOUBLE_EQ(released, lastMoved);
  EXPECT_DOUBLE_EQ(m_view.markerValue("m").value(), lastMoved);
}

TEST_F(PlotViewFixture, DragIsClampedToTheVisibleAxis) {
  m_view.setVerticalMarker("m", 3.0, "m", Qt::red, true);
  drag(pixelAt(3.0), QPointF(m_view.canvas()->width() + 200.0, 10.0));
  EXPECT_DOUBLE_EQ(m_view.markerValue("m").value(), m_view.canvasMap(QwtPlot::xBottom).s2());
}

TEST_F(PlotViewFixture, FixedMarkersAndClicksElsewhereDoNotMove) {
  m_view.setVerticalMarker("fixed", 3.0, "fixed", Qt::red, false);
  m_view.setVerticalMarker("free", 8.0, "free", Qt::red, true);
  int moves = 0;
  QObject::connect(&m_view, &PlotView::markerMoved, [&](const QString&, double) { ++moves; });
  drag(pixelAt(3.0), pixelAt(5.0));  // a zoom rectangle, not a marker drag
  drag(pixelAt(8.0) + QPointF(20.0, 0.0), pixelAt(9.0));
  EXPECT_EQ(moves, 0);
  EXPECT_EQ(m_view.markerValue("fixed").value(), 3.0);
  EXPECT_EQ(m_view.markerValue("free").value(), 8.0);
  EXPECT_TRUE(m_view.setMarkerDraggable("fixed", true));
  drag(pixelAt(3.0), pixelAt(4.0));
  EXPECT_GT(moves, 0);
  EXPECT_NE(m_view.markerValue("fixed").value(), 3.0);
}

// A horizontal level made draggable moves along y; PlotView's markerMoved / markerReleased stay for vertical
// markers (the main window shows them as times), the dragger reports the level.
TEST_F(PlotViewFixture, DraggableHorizontalMarkersMoveAlongYAndAreReportedByTheDragger) {
  m_view.setHorizontalMarker("level", 1.5, "L", Qt::green);
  EXPECT_TRUE(m_view.setMarkerDraggable("level", true));
  int viewSignals = 0;
  QObject::connect(&m_view, &PlotView::markerMoved, [&](const QString&, double) { ++viewSignals; });
  QObject::connect(&m_view, &PlotView::markerReleased, [&](const QString&, double) { ++viewSignals; });
  QString finishedId;
  double from = 0.0;
  double to = 0.0;
  QObject::connect(m_view.markerDragger(), &dm::MarkerDragger::dragFinished,
                   [&](const QString& id, double f, double t) {
                     finishedId = id;
                     from = f;
                     to = t;
                   });
  const QwtScaleMap ymap = m_view.canvasMap(QwtPlot::yLeft);
  const QPointF grab(m_view.canvas()->width() / 3.0, ymap.transform(1.5) + 2.0);
  const QPointF drop(grab.x() + 40.0, ymap.transform(-2.0));
  drag(grab, drop);
  EXPECT_EQ(viewSignals, 0);
  EXPECT_EQ(finishedId, QStringLiteral("level"));
  EXPECT_DOUBLE_EQ(from, 1.5);
  EXPECT_DOUBLE_EQ(to, ymap.invTransform(drop.y()));
  EXPECT_DOUBLE_EQ(m_view.markerValue("level").value(), to);
}

TEST_F(PlotViewFixture, RemovingTheDraggedMarkerEndsTheDragSilently) {
  m_view.setVerticalMarker("m", 3.0, "m", Qt::red, true);
  int released = 0;
  QObject::connect(&m_view, &PlotView::markerReleased, [&](const QString&, double) { ++released; });
  mouse(QEvent::MouseButtonPress, pixelAt(3.0), Qt::LeftButton, Qt::LeftButton);
  EXPECT_EQ(m_view.markerDragger()->draggedId(), QStringLiteral("m"));
  m_view.removeMarker("m");
  EXPECT_TRUE(m_view.markerDragger()->draggedId().isEmpty());
  mouse(QEvent::MouseMove, pixelAt(6.0), Qt::NoButton, Qt::LeftButton);
  mouse(QEvent::MouseButtonRelease, pixelAt(6.0), Qt::LeftButton, Qt::NoButton);
  EXPECT_EQ(released, 0);
  EXPECT_FALSE(m_view.hasMarker("m"));
}

}  // namespace
