// The timeline turns user input into frameRequested() and takes the model's answer through
// setFrame() without echoing it back; loop switch, frame-rate box and the brush's time
// window band drawn around the current frame.
#include <gtest/gtest.h>

#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QToolButton>

#include "widgets/frame_marks_bar.h"
#include "widgets/timeline_widget.h"

namespace tvm {
namespace {

TEST(TimelineWidget, SetFrameFromTheModelDoesNotEmit) {
  TimelineWidget timeline;
  timeline.setFrameCount(10);
  QSignalSpy requested(&timeline, &TimelineWidget::frameRequested);
  timeline.setFrame(4);
  EXPECT_EQ(timeline.frame(), 4);
  EXPECT_EQ(timeline.slider()->value(), 4);
  EXPECT_EQ(requested.count(), 0);
}

TEST(TimelineWidget, UserInputRequestsAFrame) {
  TimelineWidget timeline;
  timeline.setFrameCount(10);
  QSignalSpy requested(&timeline, &TimelineWidget::frameRequested);
  timeline.slider()->setValue(7);
  ASSERT_EQ(requested.count(), 1);
  EXPECT_EQ(requested.front().front().toInt(), 7);
}

TEST(TimelineWidget, PlaybackTicksAtTheFrameRateAndLoops) {
  TimelineWidget timeline;
  timeline.setFrameCount(3);
  timeline.setFps(100.0);
  // Answer requests as a model would.
  QObject::connect(&timeline, &TimelineWidget::frameRequested, &timeline,
                   [&timeline](int frame) { timeline.setFrame(frame); });
  QSignalSpy requested(&timeline, &TimelineWidget::frameRequested);
  timeline.playButton()->click();
  EXPECT_TRUE(timeline.isPlaying());
  QTRY_VERIFY_WITH_TIMEOUT(requested.count() >= 4, 2000);
  timeline.pause();
  EXPECT_EQ(requested.at(0).front().toInt(), 1);
  EXPECT_EQ(requested.at(1).front().toInt(), 2);
  EXPECT_EQ(requested.at(2).front().toInt(), 0);  // looped
  EXPECT_FALSE(timeline.playButton()->isChecked());
}

TEST(TimelineWidget, CannotPlayASingleFrame) {
  TimelineWidget timeline;
  timeline.setFrameCount(1);
  timeline.play();
  EXPECT_FALSE(timeline.isPlaying());
}

TEST(TimelineWidget, WithoutLoopPlaybackStopsAtTheLastFrame) {
  TimelineWidget timeline;
  timeline.setFrameCount(3);
  timeline.setFps(200.0);
  QObject::connect(&timeline, &TimelineWidget::frameRequested, &timeline,
                   [&timeline](int frame) { timeline.setFrame(frame); });
  timeline.loopButton()->click();  // the user turns looping off
  EXPECT_FALSE(timeline.isLooping());
  QSignalSpy requested(&timeline, &TimelineWidget::frameRequested);
  timeline.play();
  QTRY_VERIFY_WITH_TIMEOUT(!timeline.isPlaying(), 2000);
  ASSERT_EQ(requested.count(), 2);
  EXPECT_EQ(requested.at(1).front().toInt(), 2);
  EXPECT_EQ(timeline.frame(), 2);
}

TEST(TimelineWidget, FrameRateBoxShowsTheModelsRateAndSetsTheUsers) {
  TimelineWidget timeline;
  timeline.setFrameCount(10);
  timeline.setFps(25.0);  // the sequence's own
  EXPECT_DOUBLE_EQ(timeline.fpsBox()->value(), 25.0);
  timeline.fpsBox()->setValue(12.5);  // as if typed
  EXPECT_DOUBLE_EQ(timeline.fps(), 12.5);
  EXPECT_EQ(timeline.tickIntervalMs(), 80);  // 1000 / 12.5
  // A new sequence's rate replaces the user's.
  timeline.setFps(30.0);
  EXPECT_DOUBLE_EQ(timeline.fpsBox()->value(), 30.0);
  EXPECT_EQ(timeline.tickIntervalMs(), 33);
}

TEST(TimelineWidget, StepButtonsRequestNeighbouringAndEndFrames) {
  TimelineWidget timeline;
  timeline.setFrameCount(10);
  timeline.setFrame(4);
  QSignalSpy requested(&timeline, &TimelineWidget::frameRequested);
  timeline.nextButton()->click();
  timeline.previousButton()->click();
  timeline.lastButton()->click();
  timeline.firstButton()->click();
  ASSERT_EQ(requested.count(), 4);
  EXPECT_EQ(requested.at(0).front().toInt(), 5);
  EXPECT_EQ(requested.at(1).front().toInt(), 3);
  EXPECT_EQ(requested.at(2).front().toInt(), 9);
  EXPECT_EQ(requested.at(3).front().toInt(), 0);
}

// Linear window of half width 5 around frame 10 of 30: shaded 1 − |Δ|/5 in its frames'
// columns, strongest at the current frame, nothing from 5 frames away; it follows the frame.
TEST(TimelineWidget, DrawsTheTimeWindowAroundTheCurrentFrame) {
  TimelineWidget timeline;
  timeline.resize(700, 60);
  timeline.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&timeline));
  timeline.setFrameCount(30);
  timeline.setFrame(10);
  timeline.setTimeWindow({WindowShape::Linear, 5.0});
  FrameMarksBar* bar = timeline.marksBar();
  ASSERT_EQ(bar->band().size(), 30u);
  const QColor background = bar->palette().color(bar->backgroundRole());
  auto blueness = [&](const QImage& image, int frame) {
    const QColor c = image.pixelColor(bar->frameX(frame), bar->height() / 2);
    return c.blue() - c.red();
  };
  QImage image = bar->grab().toImage();
  const int base = background.blue() - background.red();
  EXPECT_GT(blueness(image, 10), blueness(image, 12) + 10);
  EXPECT_GT(blueness(image, 12), blueness(image, 14) + 10);
  EXPECT_GT(blueness(image, 14), base + 5);
  EXPECT_NEAR(blueness(image, 8), blueness(image, 12), 3);  // symmetric
  EXPECT_NEAR(blueness(image, 15), base, 3);
  EXPECT_NEAR(blueness(image, 5), base, 3);
  EXPECT_NEAR(blueness(image, 25), base, 3);

  timeline.setFrame(20);
  image = bar->grab().toImage();
  EXPECT_NEAR(blueness(image, 10), base, 3);
  EXPECT_GT(blueness(image, 20), base + 40);

  // "All frames" (the default) draws no band.
  timeline.setTimeWindow({});
  EXPECT_TRUE(bar->band().empty());
}

}  // namespace
}  // namespace tvm
