// The timeline turns user input into frameRequested() and takes the model's answer through
// setFrame() without echoing it back.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QToolButton>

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

}  // namespace
}  // namespace tvm
