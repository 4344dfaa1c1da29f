#include <gtest/gtest.h>

#include "engine/gpu/texture.hpp"
#include "engine/gpu/timer.hpp"
#include "tests/gpu/support/gl_test.hpp"

namespace fovea::gpu {
namespace {

// Some GL work to time: clears of a texture.
void work(const Texture2D& target) {
  const float value[] = {0.25f, 0.5f, 0.75f, 1.0f};
  for (int i = 0; i < 4; ++i) glClearTexImage(target.id(), 0, GL_RGBA, GL_FLOAT, value);
}

TEST(PassTimer, ChoosesFencedTimingOnSoftwareRasterisers) {
  ContextInfo software;
  software.softwareRenderer = true;
  ContextInfo hardware;
  EXPECT_EQ(chooseTimingMode(software), TimingMode::fenced);
  EXPECT_EQ(chooseTimingMode(hardware), TimingMode::gpuQueries);
  EXPECT_EQ(chooseTimingMode(software, TimingMode::gpuQueries), TimingMode::gpuQueries);
  EXPECT_EQ(chooseTimingMode(test::glContext().info()), test::glContext().info().softwareRenderer
                                                            ? TimingMode::fenced
                                                            : TimingMode::gpuQueries);
}

TEST(PassTimer, FencedModeReportsEveryPassOfTheFrame) {
  auto target = Texture2D::create("timed", {256, 256, TextureFormat::rgba8});
  ASSERT_TRUE(target);
  PassTimer timer(TimingMode::fenced);
  timer.beginFrame();
  timer.beginPass("first");
  work(*target);
  timer.endPass();
  timer.beginPass("second");
  work(*target);
  timer.endPass();
  timer.endFrame();
  const FrameTimings& t = timer.latest();
  EXPECT_EQ(t.mode, TimingMode::fenced);
  EXPECT_EQ(t.frame, 1u);
  ASSERT_EQ(t.passes.size(), 2u);
  EXPECT_EQ(t.passes[0].name, "first");
  EXPECT_EQ(t.passes[1].name, "second");
  EXPECT_GT(t.passes[0].milliseconds, 0.0);
  EXPECT_DOUBLE_EQ(t.totalMs(), t.passes[0].milliseconds + t.passes[1].milliseconds);
  EXPECT_FALSE(t.passMs("third").has_value());
}

TEST(PassTimer, QueryModeDeliversFramesLaterWithoutStalling) {
  auto target = Texture2D::create("timed", {64, 64, TextureFormat::rgba8});
  ASSERT_TRUE(target);
  PassTimer timer(TimingMode::gpuQueries);
  for (int frame = 0; frame < 6; ++frame) {
    timer.beginFrame();
    timer.beginPass("clear");
    work(*target);
    timer.endPass();
    timer.endFrame();
  }
  glFinish();
  // Frames 1..6 were recorded; after a finish at least the frames before the
  // last are collected on the next endFrame, so some frame >= 4 is published.
  timer.beginFrame();
  timer.endFrame();
  const FrameTimings& t = timer.latest();
  EXPECT_EQ(t.mode, TimingMode::gpuQueries);
  EXPECT_GE(t.frame, 4u);
  ASSERT_EQ(t.passes.size(), 1u);
  EXPECT_EQ(t.passes[0].name, "clear");
  EXPECT_GE(t.passes[0].milliseconds, 0.0);
}

// finish() waits for the frames in flight, and takeFinished() hands over
// every completed frame once, in order: none is skipped, as latest() alone
// would skip frames that complete together.
TEST(PassTimer, QueryModeFinishHandsOverEveryFrameOnce) {
  auto target = Texture2D::create("timed", {64, 64, TextureFormat::rgba8});
  ASSERT_TRUE(target);
  PassTimer timer(TimingMode::gpuQueries);
  std::vector<std::uint64_t> frames;
  for (int frame = 0; frame < 5; ++frame) {
    timer.beginFrame();
    timer.beginPass("clear");
    work(*target);
    timer.endPass();
    timer.endFrame();
    for (const auto& t : timer.takeFinished()) frames.push_back(t.frame);
  }
  timer.finish();
  for (const auto& t : timer.takeFinished()) frames.push_back(t.frame);
  EXPECT_EQ(frames, (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
  EXPECT_EQ(timer.latest().frame, 5u);
  EXPECT_TRUE(timer.takeFinished().empty());
}

// The kind tag (graph::PassKind, a number to the timer) comes back with each
// pass in either mode, and medians keep it: sums by kind rely on it.
TEST(PassTimer, BothModesKeepEachPassesKindTag) {
  auto target = Texture2D::create("timed", {64, 64, TextureFormat::rgba8});
  ASSERT_TRUE(target);
  for (TimingMode mode : {TimingMode::fenced, TimingMode::gpuQueries}) {
    SCOPED_TRACE(timingModeName(mode));
    PassTimer timer(mode);
    for (int frame = 0; frame < 3; ++frame) {
      timer.beginFrame();
      timer.beginPass("tagged", 7u);
      work(*target);
      timer.endPass();
      timer.beginPass("untagged");
      timer.endPass();
      timer.endFrame();
    }
    timer.finish();
    const std::vector<FrameTimings> frames = timer.takeFinished();
    ASSERT_EQ(frames.size(), 3u);
    for (const FrameTimings& t : frames) {
      ASSERT_EQ(t.passes.size(), 2u);
      EXPECT_EQ(t.passes[0].kind, 7u);
      EXPECT_EQ(t.passes[1].kind, 0u);
    }
    const FrameTimings median = medianTimings(frames);
    ASSERT_EQ(median.passes.size(), 2u);
    EXPECT_EQ(median.passes[0].kind, 7u);
    EXPECT_EQ(median.passes[1].kind, 0u);
  }
}

TEST(PassTimer, FencedModeHandsOverEachFrameAsItEnds) {
  PassTimer timer(TimingMode::fenced);
  for (int frame = 0; frame < 3; ++frame) {
    timer.beginFrame();
    timer.beginPass("p");
    timer.endPass();
    timer.endFrame();
  }
  timer.finish();
  const auto taken = timer.takeFinished();
  ASSERT_EQ(taken.size(), 3u);
  EXPECT_EQ(taken.front().frame, 1u);
  EXPECT_EQ(taken.back().frame, 3u);
}

TEST(TimedFrames, NameTheFramesAndTheWarmup) {
  EXPECT_EQ(describeTimedFrames({}, 2), "no frame timed");
  EXPECT_EQ(describeTimedFrames({3}, 2), "frame 3 (after 2 warm-up)");
  EXPECT_EQ(describeTimedFrames({3, 4, 5, 6, 7}, 2), "median of frames 3\u20137 (after 2 warm-up)");
  EXPECT_EQ(describeTimedFrames({3, 5, 6}, 2), "median of frames 3, 5, 6 (after 2 warm-up)");
}

TEST(TimedFrames, MedianPerPass) {
  const auto frame = [](std::uint64_t n, double a, double b) {
    return FrameTimings{TimingMode::fenced, n, {{"a", a}, {"b", b}}};
  };
  const FrameTimings m =
      medianTimings({frame(3, 1.0, 10.0), frame(4, 5.0, 30.0), frame(5, 2.0, 20.0)});
  EXPECT_EQ(m.frame, 5u);
  ASSERT_EQ(m.passes.size(), 2u);
  EXPECT_EQ(m.passes[0].name, "a");
  EXPECT_DOUBLE_EQ(m.passes[0].milliseconds, 2.0);
  EXPECT_DOUBLE_EQ(m.passes[1].milliseconds, 20.0);
  EXPECT_TRUE(medianTimings({}).passes.empty());
}

}  // namespace
}  // namespace fovea::gpu
