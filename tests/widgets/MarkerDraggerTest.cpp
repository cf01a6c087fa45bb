// MarkerDragger on a bare QwtPlot: hit tests within the tolerance, the drag cycle's signals and values for
// handles moved along x and along y, bars, fixed handles, limits, cancel and the hover cursor.

#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <qwt_interval.h>
#include <qwt_plot.h>
#include <qwt_scale_map.h>
#include <QApplication>
#include <QMouseEvent>
#include <QString>
#include <QWidget>

#include "widgets/MarkerDragger.h"

namespace {

using dm::MarkerDragger;
using Handle = MarkerDragger::Handle;

//! What the dragger reported, in order.
struct Record {
  QStringList started;
  std::vector<double> moves;
  QString finishedId;
  double from = -1.0;
  double to = -1.0;
  QStringList clicks;
};

//! Installed on the canvas before the dragger, so it sees what the dragger lets through (the zoomer's place).
class Behind final : public QObject {
 public:
  int seen = 0;

 protected:
  bool eventFilter(QObject*, QEvent* event) override {
    const QEvent::Type t = event->type();
    if (t == QEvent::MouseButtonPress || t == QEvent::MouseMove || t == QEvent::MouseButtonRelease) ++seen;
    return false;
  }
};

class MarkerDraggerFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    m_plot.setAxisScale(QwtPlot::xBottom, 0.0, 10.0);
    m_plot.setAxisScale(QwtPlot::yLeft, -5.0, 5.0);
    m_plot.resize(800, 500);
    m_plot.show();
    QApplication::processEvents();
    m_plot.replot();
    m_plot.canvas()->installEventFilter(&m_behind);
    m_dragger = new MarkerDragger(&m_plot);  // owned by the plot
    m_dragger->setHandleSource([this] { return m_handles; });
    QObject::connect(m_dragger, &MarkerDragger::dragStarted, [this](const QString& id, double value) {
      m_record.started << id;
      m_record.from = value;
    });
    QObject::connect(m_dragger, &MarkerDragger::dragged,
                     [this](const QString&, double v) { m_record.moves.push_back(v); });
    QObject::connect(m_dragger, &MarkerDragger::dragFinished, [this](const QString& id, double from, double to) {
      m_record.finishedId = id;
      m_record.from = from;
      m_record.to = to;
    });
    QObject::connect(m_dragger, &MarkerDragger::clicked, [this](const QString& id) { m_record.clicks << id; });
  }

  [[nodiscard]] QwtScaleMap xMap() const { return m_plot.canvasMap(QwtPlot::xBottom); }
  [[nodiscard]] QwtScaleMap yMap() const { return m_plot.canvasMap(QwtPlot::yLeft); }
  //! Canvas pixel of plot point (x, y).
  [[nodiscard]] QPointF pixel(double x, double y) const { return {xMap().transform(x), yMap().transform(y)}; }

  //! Sends one mouse event to the canvas; true when a filter consumed it.
  bool mouse(QEvent::Type type, const QPointF& pos, Qt::MouseButton button, Qt::MouseButtons buttons,
             Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
    QMouseEvent event(type, pos, m_plot.canvas()->mapToGlobal(pos.toPoint()), button, buttons, modifiers);
    const int before = m_behind.seen;
    QApplication::sendEvent(m_plot.canvas(), &event);
    return m_behind.seen == before;
  }
  bool press(const QPointF& p) { return mouse(QEvent::MouseButtonPress, p, Qt::LeftButton, Qt::LeftButton); }
  bool move(const QPointF& p) { return mouse(QEvent::MouseMove, p, Qt::NoButton, Qt::LeftButton); }
  bool hover(const QPointF& p) { return mouse(QEvent::MouseMove, p, Qt::NoButton, Qt::NoButton); }
  bool release(const QPointF& p) { return mouse(QEvent::MouseButtonRelease, p, Qt::LeftButton, Qt::NoButton); }

  static Handle line(const QString& id, Qt::Orientation along, double value) {
    Handle h;
    h.id = id;
    h.along = along;
    h.value = value;
    return h;
  }

  Behind m_behind;  // outlives the plot's canvas
  QwtPlot m_plot;
  MarkerDragger* m_dragger = nullptr;
  std::vector<Handle> m_handles;
  Record m_record;
};

// A vertical line at x = 3, moved along x.
TEST_F(MarkerDraggerFixture, VerticalLineIsGrabbedWithinTheToleranceAndMovedAlongX) {
  m_handles = {line("v", Qt::Horizontal, 3.0)};
  const double tol = m_dragger->tolerance();
  ASSERT_GT(tol, 2.0);
  // Outside the tolerance: no drag, and the press is not consumed (the zoomer behind gets it).
  EXPECT_FALSE(press(pixel(3.0, 0.0) + QPointF(tol + 2.0, 0.0)));
  EXPECT_TRUE(m_record.started.isEmpty());
  EXPECT_TRUE(m_dragger->draggedId().isEmpty());
  EXPECT_FALSE(release(pixel(3.0, 0.0) + QPointF(tol + 2.0, 0.0)));
  EXPECT_TRUE(m_record.finishedId.isEmpty());

  // Within it (y does not matter for a line moved along x).
  EXPECT_TRUE(press(pixel(3.0, 4.0) + QPointF(tol - 1.0, 0.0)));
  EXPECT_EQ(m_record.started, QStringList{"v"});
  EXPECT_EQ(m_dragger->draggedId(), QStringLiteral("v"));
  EXPECT_DOUBLE_EQ(m_record.from, 3.0);
  const QPointF to = pixel(7.0, -2.0) + QPointF(1.5, 0.0);
  EXPECT_TRUE(move(pixel(5.0, 0.0)));
  EXPECT_TRUE(move(to));
  ASSERT_EQ(m_record.moves.size(), 2U);
  const double expected = xMap().invTransform(to.x());
  EXPECT_DOUBLE_EQ(m_record.moves.back(), expected);
  EXPECT_NEAR(m_record.moves.back(), 7.0, 2.0 * xMap().sDist() / xMap().pDist());
  EXPECT_TRUE(release(to));
  EXPECT_EQ(m_record.finishedId, QStringLiteral("v"));
  EXPECT_DOUBLE_EQ(m_record.from, 3.0);
  EXPECT_DOUBLE_EQ(m_record.to, expected);
  EXPECT_TRUE(m_dragger->draggedId().isEmpty());
  // The drag is over: further moves are not consumed.
  EXPECT_FALSE(move(pixel(8.0, 0.0)));
  EXPECT_EQ(m_record.moves.size(), 2U);
}

// A horizontal line at y = 1, moved along y (the y axis runs upwards in pixels downwards).
TEST_F(MarkerDraggerFixture, HorizontalLineIsGrabbedWithinTheToleranceAndMovedAlongY) {
  m_handles = {line("h", Qt::Vertical, 1.0)};
  const double tol = m_dragger->tolerance();
  EXPECT_FALSE(press(pixel(5.0, 1.0) + QPointF(0.0, -(tol + 2.0))));
  EXPECT_TRUE(m_record.started.isEmpty());
  // Far from it in x but on it in y: a line moved along y is grabbed anywhere along it.
  EXPECT_TRUE(press(pixel(0.5, 1.0) + QPointF(0.0, tol - 1.0)));
  EXPECT_EQ(m_record.started, QStringList{"h"});
  const QPointF to = pixel(9.0, -3.0);
  EXPECT_TRUE(move(to));
  ASSERT_EQ(m_record.moves.size(), 1U);
  const double expected = yMap().invTransform(to.y());
  EXPECT_DOUBLE_EQ(m_record.moves.back(), expected);
  EXPECT_NEAR(expected, -3.0, 1e-9);
  EXPECT_TRUE(release(to));
  EXPECT_EQ(m_record.finishedId, QStringLiteral("h"));
  EXPECT_DOUBLE_EQ(m_record.from, 1.0);
  EXPECT_DOUBLE_EQ(m_record.to, expected);
}

TEST_F(MarkerDraggerFixture, OnlyAPlainLeftPressStartsADrag) {
  m_handles = {line("v", Qt::Horizontal, 3.0)};
  EXPECT_FALSE(mouse(QEvent::MouseButtonPress, pixel(3.0, 0.0), Qt::RightButton, Qt::RightButton));
  EXPECT_FALSE(mouse(QEvent::MouseButtonPress, pixel(3.0, 0.0), Qt::LeftButton, Qt::LeftButton, Qt::ControlModifier));
  EXPECT_TRUE(m_record.started.isEmpty());
  // A release without a drag is left to the others.
  EXPECT_FALSE(release(pixel(3.0, 0.0)));
  EXPECT_TRUE(m_record.finishedId.isEmpty());
}

TEST_F(MarkerDraggerFixture, ReleaseWithoutMoveFinishesWhereItStarted) {
  m_handles = {line("v", Qt::Horizontal, 3.0)};
  EXPECT_TRUE(press(pixel(3.0, 0.0) + QPointF(1.0, 0.0)));
  EXPECT_TRUE(release(pixel(3.0, 0.0) + QPointF(1.0, 0.0)));
  EXPECT_TRUE(m_record.moves.empty());
  EXPECT_EQ(m_record.finishedId, QStringLiteral("v"));
  EXPECT_DOUBLE_EQ(m_record.to, m_record.from);
}

TEST_F(MarkerDraggerFixture, TheNearestHandleWinsAndFarOnesAreIgnored) {
  const double pixelX = xMap().sDist() / xMap().pDist();
  m_handles = {line("a", Qt::Horizontal, 3.0), line("b", Qt::Horizontal, 3.0 + 4.0 * pixelX),
               line("c", Qt::Horizontal, 8.0)};
  EXPECT_EQ(m_dragger->handleAt(pixel(3.0, 0.0) + QPointF(1.0, 0.0)), QStringLiteral("a"));
  EXPECT_EQ(m_dragger->handleAt(pixel(3.0, 0.0) + QPointF(3.0, 0.0)), QStringLiteral("b"));
  EXPECT_EQ(m_dragger->handleAt(pixel(8.0, 0.0)), QStringLiteral("c"));
  EXPECT_TRUE(m_dragger->handleAt(pixel(5.5, 0.0)).isEmpty());
  m_dragger->setTolerance(0.5);
  EXPECT_TRUE(m_dragger->handleAt(pixel(8.0, 0.0) + QPointF(1.0, 0.0)).isEmpty());
  EXPECT_THROW(m_dragger->setTolerance(-1.0), std::invalid_argument);
}

TEST_F(MarkerDraggerFixture, DragsStayInsideTheShownScaleOrTheHandlesLimits) {
  m_handles = {line("v", Qt::Horizontal, 3.0)};
  press(pixel(3.0, 0.0));
  move(QPointF(m_plot.canvas()->width() + 200.0, 10.0));
  ASSERT_FALSE(m_record.moves.empty());
  EXPECT_DOUBLE_EQ(m_record.moves.back(), xMap().s2());
  release(QPointF(m_plot.canvas()->width() + 200.0, 10.0));

  Handle limited = line("w", Qt::Vertical, 0.0);
  limited.limits = QwtInterval(-1.0, 2.0);
  m_handles = {limited};
  press(pixel(5.0, 0.0));
  move(pixel(5.0, 4.0));
  EXPECT_DOUBLE_EQ(m_record.moves.back(), 2.0);
  move(pixel(5.0, -4.0));
  EXPECT_DOUBLE_EQ(m_record.moves.back(), -1.0);
  release(pixel(5.0, -4.0));
  EXPECT_DOUBLE_EQ(m_record.to, -1.0);
}

// A bar from force 0 to 6 on x, in the band y = 1..2: grabbed inside the band up to the tolerance past its end.
TEST_F(MarkerDraggerFixture, BarsAreGrabbedInTheirBandAndMovedAtTheirEnd) {
  Handle bar = line("bar", Qt::Horizontal, 6.0);
  bar.across = QwtInterval(1.0, 2.0);
  m_handles = {bar};
  const double tol = m_dragger->tolerance();
  EXPECT_TRUE(m_dragger->handleAt(pixel(2.0, 1.5)) == QStringLiteral("bar"));  // on the bar
  EXPECT_TRUE(m_dragger->handleAt(pixel(6.0, 1.5) + QPointF(tol - 1.0, 0.0)) == QStringLiteral("bar"));
  EXPECT_TRUE(m_dragger->handleAt(pixel(6.0, 1.5) + QPointF(tol + 1.0, 0.0)).isEmpty());  // past its end
  EXPECT_TRUE(m_dragger->handleAt(pixel(2.0, 2.5)).isEmpty());                            // outside the band
  EXPECT_FALSE(press(pixel(2.0, 0.5)));
  EXPECT_TRUE(m_record.started.isEmpty());

  EXPECT_TRUE(press(pixel(5.9, 1.5)));
  EXPECT_EQ(m_record.started, QStringList{"bar"});
  const QPointF to = pixel(8.5, 1.2);
  EXPECT_TRUE(move(to));
  EXPECT_TRUE(release(to));
  EXPECT_DOUBLE_EQ(m_record.from, 6.0);
  EXPECT_DOUBLE_EQ(m_record.to, xMap().invTransform(to.x()));
}

// A bar along y (its value on the y axis, its band on x).
TEST_F(MarkerDraggerFixture, BarsAlongYAreMovedAlongY) {
  Handle bar = line("column", Qt::Vertical, 3.0);
  bar.across = QwtInterval(4.0, 5.0);
  bar.origin = -5.0;
  m_handles = {bar};
  EXPECT_TRUE(m_dragger->handleAt(pixel(4.5, 0.0)) == QStringLiteral("column"));
  EXPECT_TRUE(m_dragger->handleAt(pixel(5.5, 0.0)).isEmpty());
  EXPECT_TRUE(press(pixel(4.5, 2.9)));
  const QPointF to = pixel(4.0, 4.0);
  EXPECT_TRUE(move(to));
  EXPECT_TRUE(release(to));
  EXPECT_EQ(m_record.finishedId, QStringLiteral("column"));
  EXPECT_DOUBLE_EQ(m_record.to, yMap().invTransform(to.y()));
}

TEST_F(MarkerDraggerFixture, FixedHandlesAreClickedButNotDragged) {
  Handle h = line("locked", Qt::Horizontal, 3.0);
  h.fixed = true;
  m_handles = {h};
  EXPECT_TRUE(press(pixel(3.0, 0.0)));
  EXPECT_EQ(m_record.clicks, QStringList{"locked"});
  EXPECT_TRUE(m_record.started.isEmpty());
  EXPECT_FALSE(move(pixel(6.0, 0.0)));
  EXPECT_FALSE(release(pixel(6.0, 0.0)));
  EXPECT_TRUE(m_record.moves.empty());
  EXPECT_TRUE(m_record.finishedId.isEmpty());
}

TEST_F(MarkerDraggerFixture, CancelEndsTheDragWithoutAFinish) {
  m_handles = {line("v", Qt::Horizontal, 3.0)};
  press(pixel(3.0, 0.0));
  m_dragger->cancel(QStringLiteral("other"));
  EXPECT_EQ(m_dragger->draggedId(), QStringLiteral("v"));
  m_dragger->cancel(QStringLiteral("v"));
  EXPECT_TRUE(m_dragger->draggedId().isEmpty());
  EXPECT_FALSE(move(pixel(5.0, 0.0)));
  EXPECT_FALSE(release(pixel(5.0, 0.0)));
  EXPECT_TRUE(m_record.moves.empty());
  EXPECT_TRUE(m_record.finishedId.isEmpty());
}

TEST_F(MarkerDraggerFixture, TheHoverCursorTellsWhatCanBeDragged) {
  Handle bar = line("bar", Qt::Horizontal, 6.0);
  bar.across = QwtInterval(-4.0, -3.0);
  m_handles = {line("v", Qt::Horizontal, 3.0), line("h", Qt::Vertical, 2.0), bar};
  QWidget* canvas = m_plot.canvas();
  EXPECT_FALSE(hover(pixel(3.0, 0.0)));  // hovering is not consumed
  EXPECT_EQ(canvas->cursor().shape(), Qt::SplitHCursor);
  hover(pixel(8.0, 2.0));
  EXPECT_EQ(canvas->cursor().shape(), Qt::SplitVCursor);
  hover(pixel(5.0, -3.5));
  EXPECT_EQ(canvas->cursor().shape(), Qt::SizeHorCursor);
  hover(pixel(8.0, -1.0));
  EXPECT_EQ(canvas->cursor().shape(), Qt::CrossCursor);
  m_dragger->setIdleCursor(Qt::ArrowCursor);
  hover(pixel(8.0, -1.0));
  EXPECT_EQ(canvas->cursor().shape(), Qt::ArrowCursor);
}

}  // namespace
