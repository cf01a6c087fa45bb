// ResistanceBarChart's S0 bars through the marker dragger: hit test, click, locked bars, the clamped drag.

#include <algorithm>

#include <gtest/gtest.h>
#include <qwt_plot.h>
#include <qwt_scale_map.h>
#include <QApplication>
#include <QMouseEvent>
#include <QVector>

#include "widgets/MarkerDragger.h"
#include "widgets/ResistanceBarChart.h"

namespace {

using dm::ResistanceBarChart;

class ResistanceBarChartFixture : public ::testing::Test {
 protected:
  void SetUp() override {
    Eigen::VectorXd lower(3), ultimate(3), damping(3);
    lower << 2.0, 4.0, 6.0;
    ultimate << 100e3, 200e3, 150e3;
    damping << 50e3, 80e3, 60e3;
    m_chart.setElements(lower, ultimate, damping, QVector<bool>{false, true, false});
    m_chart.resize(700, 500);
    m_chart.show();
    QApplication::processEvents();
    m_chart.replot();
    QObject::connect(&m_chart, &ResistanceBarChart::elementClicked, [this](int e) { m_clicked << e; });
    QObject::connect(&m_chart, &ResistanceBarChart::ultimateEditRequested, [this](int e, double v) {
      m_edited << e;
      m_value_N = v;
    });
  }

  void mouse(QEvent::Type type, const QPointF& pos, Qt::MouseButton button, Qt::MouseButtons buttons) {
    QMouseEvent event(type, pos, m_chart.canvas()->mapToGlobal(pos.toPoint()), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(m_chart.canvas(), &event);
  }

  ResistanceBarChart m_chart;
  QVector<int> m_clicked;
  QVector<int> m_edited;
  double m_value_N = -1.0;
};

TEST_F(ResistanceBarChartFixture, BarsAreFoundInTheirBandAndUpToTheToleranceBeyondTheirEnd) {
  const double tol = m_chart.markerDragger()->tolerance();
  for (int e = 0; e < 3; ++e) {
    const QRectF bar = m_chart.ultimateBarRect(e);
    ASSERT_TRUE(bar.isValid());
    EXPECT_EQ(m_chart.ultimateBarAt(bar.center()), e);
    EXPECT_EQ(m_chart.ultimateBarAt(QPointF(bar.right() + tol - 1.0, bar.center().y())), e);
    EXPECT_EQ(m_chart.ultimateBarAt(QPointF(bar.right() + tol + 2.0, bar.center().y())), -1);
    EXPECT_EQ(m_chart.ultimateBarAt(m_chart.dampingBarRect(e).center()), -1);  // the damping bar is no handle
  }
}

TEST_F(ResistanceBarChartFixture, AClickSelectsAndALockedBarDoesNotMove) {
  const QPointF onBar0 = m_chart.ultimateBarRect(0).center();
  mouse(QEvent::MouseButtonPress, onBar0, Qt::LeftButton, Qt::LeftButton);
  mouse(QEvent::MouseButtonRelease, onBar0, Qt::LeftButton, Qt::NoButton);
  EXPECT_EQ(m_clicked, QVector<int>{0});
  EXPECT_TRUE(m_edited.isEmpty());

  const QRectF locked = m_chart.ultimateBarRect(1);
  mouse(QEvent::MouseButtonPress, locked.center(), Qt::LeftButton, Qt::LeftButton);
  EXPECT_EQ(m_clicked, (QVector<int>{0, 1}));  // at the press
  mouse(QEvent::MouseMove, QPointF(locked.right() + 60.0, locked.center().y()), Qt::NoButton, Qt::LeftButton);
  mouse(QEvent::MouseButtonRelease, QPointF(locked.right() + 60.0, locked.center().y()), Qt::LeftButton, Qt::NoButton);
  EXPECT_TRUE(m_edited.isEmpty());
  EXPECT_EQ(m_chart.ultimateBarRect(1), locked);
}

TEST_F(ResistanceBarChartFixture, ADragPastTheAxisEndRequestsTheForceAtTheEnd) {
  const QRectF bar = m_chart.ultimateBarRect(2);
  const QPointF grab(bar.right() - 1.0, bar.center().y());
  mouse(QEvent::MouseButtonPress, grab, Qt::LeftButton, Qt::LeftButton);
  const QPointF half(bar.right() + 30.0, bar.center().y());
  mouse(QEvent::MouseMove, half, Qt::NoButton, Qt::LeftButton);
  // The preview: the bar is drawn to the cursor while dragging.
  EXPECT_NEAR(m_chart.ultimateBarRect(2).right(), half.x(), 1.0);
  const QPointF beyond(m_chart.canvas()->width() + 300.0, bar.center().y());
  mouse(QEvent::MouseMove, beyond, Qt::NoButton, Qt::LeftButton);
  mouse(QEvent::MouseButtonRelease, beyond, Qt::LeftButton, Qt::NoButton);
  ASSERT_EQ(m_edited, QVector<int>{2});
  EXPECT_TRUE(m_clicked.isEmpty());
  const QwtScaleMap map = m_chart.canvasMap(QwtPlot::xBottom);
  EXPECT_DOUBLE_EQ(m_value_N, std::max(map.s1(), map.s2()) / m_chart.forceScale());
  // The chart never changes its data itself: after the drop the bar is back at its S0.
  EXPECT_EQ(m_chart.ultimateBarRect(2), bar);
}

}  // namespace
