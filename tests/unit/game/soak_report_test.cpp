// The soak's verdict (game/soak_report.hpp) fails on each thing it judges —
// one more live texture, buffer, framebuffer or program, resident memory
// grown by more than 2 MB, a cell not rendered before the baseline — and
// says which; samplers and vertex arrays are reported, not judged.
#include "game/soak_report.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace fovea;
using namespace fovea::game;
using ::testing::HasSubstr;

namespace {

SoakFigures steady() {
  SoakFigures f;
  f.setup = "test";
  f.frames = 10000;
  f.cellCount = 54;
  f.cellsBeforeBaseline = 54;
  const gpu::LiveGlObjects live{.textures = 40,
                                .buffers = 12,
                                .framebuffers = 9,
                                .programs = 30,
                                .samplers = 2,
                                .vertexArrays = 3};
  f.baseline = {1000, 200'000'000, live};
  f.end = {10000, 200'000'000 + kSoakRssGrowthLimitBytes, live};
  f.highestRssAfterBaseline = f.end;
  return f;
}

}  // namespace

TEST(SoakReport, PassesAtTheLimitAndSaysSo) {
  const SoakFigures f = steady();
  const SoakVerdict verdict = judgeSoak(f);
  EXPECT_TRUE(verdict.pass);
  const std::string text = describeSoak(f, verdict);
  EXPECT_THAT(text, HasSubstr("result: PASS"));
  EXPECT_THAT(text, HasSubstr("+2.000 MB"));
}

TEST(SoakReport, OneMoreObjectOfAJudgedKindFails) {
  for (auto kind : {&gpu::LiveGlObjects::textures, &gpu::LiveGlObjects::buffers,
                    &gpu::LiveGlObjects::framebuffers, &gpu::LiveGlObjects::programs}) {
    SoakFigures f = steady();
    f.end.live.*kind += 1;
    const SoakVerdict verdict = judgeSoak(f);
    EXPECT_FALSE(verdict.pass);
    ASSERT_EQ(verdict.failures.size(), 1u);
    EXPECT_THAT(verdict.failures[0], HasSubstr("at frame 1000"));
    EXPECT_THAT(describeSoak(f, verdict), HasSubstr("result: FAIL"));
  }
  SoakFigures fewer = steady();
  fewer.end.live.textures -= 1;  // fewer is a difference too: something was lost or doubled early
  EXPECT_FALSE(judgeSoak(fewer).pass);
}

TEST(SoakReport, SamplersAndVertexArraysAreReportedNotJudged) {
  SoakFigures f = steady();
  f.end.live.samplers += 1;
  f.end.live.vertexArrays += 1;
  EXPECT_TRUE(judgeSoak(f).pass);
}

TEST(SoakReport, MemoryGrownPastTheLimitFails) {
  SoakFigures f = steady();
  f.end.rssBytes += 1;
  const SoakVerdict verdict = judgeSoak(f);
  EXPECT_FALSE(verdict.pass);
  ASSERT_EQ(verdict.failures.size(), 1u);
  EXPECT_THAT(verdict.failures[0], HasSubstr("resident memory grew by +2.000 MB"));
}

TEST(SoakReport, ACellLeftForAfterTheBaselineFails) {
  SoakFigures f = steady();
  f.cellsBeforeBaseline = 53;
  const SoakVerdict verdict = judgeSoak(f);
  EXPECT_FALSE(verdict.pass);
  EXPECT_THAT(verdict.failures.at(0), HasSubstr("only 53 of the 54 AO cells"));
}
