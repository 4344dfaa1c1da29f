// The bounded queue drops the oldest samples and counts them.
#include "engine/gaze/sample_queue.hpp"

#include <thread>

#include <gtest/gtest.h>

namespace fovea::gaze {
namespace {

GazeSample at(double t) { return GazeSample{t, {t, -t}, true, 1.0f, GazeSource::synthetic}; }

TEST(SampleQueue, DropsOldestWhenFull) {
  SampleQueue queue(4);
  for (int i = 0; i < 10; ++i) queue.push(at(i));
  std::vector<GazeSample> out;
  queue.drainInto(out);
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out.front().timeSec, 6.0);  // 0..5 dropped
  EXPECT_EQ(out.back().timeSec, 9.0);
  EXPECT_EQ(queue.dropped(), 6u);
  EXPECT_EQ(queue.delivered(), 4u);
  out.clear();
  queue.drainInto(out);
  EXPECT_TRUE(out.empty());
}

TEST(SampleQueue, ProducerThreadAndConsumerKeepOrder) {
  SampleQueue queue(64);
  constexpr int kCount = 20000;
  std::thread producer([&] {
    for (int i = 0; i < kCount; ++i) queue.push(at(i));
  });
  std::vector<GazeSample> out;
  while (queue.delivered() + queue.dropped() < kCount) queue.drainInto(out);
  producer.join();
  queue.drainInto(out);
  EXPECT_EQ(out.size() + queue.dropped(), size_t(kCount));
  for (size_t i = 1; i < out.size(); ++i) ASSERT_LT(out[i - 1].timeSec, out[i].timeSec);
}

}  // namespace
}  // namespace fovea::gaze
