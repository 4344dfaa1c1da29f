// shaders/include/constants.glsl against the C++ constants it mirrors. The
// shaders are compiled at run time, so no compiler sees both sides: without
// this test one could change alone and the GPU and its CPU twins would
// silently disagree (a kernel cut short, a different fovea).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <optional>
#include <regex>
#include <string>

#include "engine/ao/gtao_work.hpp"
#include "engine/ao/ssao_kernel.hpp"
#include "engine/core/file.hpp"
#include "engine/foveation/gd_csf.hpp"
#include "engine/foveation/sample_budget.hpp"

namespace fovea {
namespace {

const std::filesystem::path kShaders = std::filesystem::path(FOVEA_SOURCE_DIR) / "shaders";

std::string constantsFile() {
  auto text = core::readTextFile(kShaders / "include/constants.glsl");
  EXPECT_TRUE(text) << text.error().message;
  return text.value_or(std::string());
}

// The literal of `const TYPE NAME = LITERAL;` (one line, the form
// constants.glsl promises), or nothing when the file does not define it so.
std::optional<std::string> literalOf(const std::string& text, const std::string& type,
                                     const std::string& name) {
  const std::regex declaration("(^|\\n)const " + type + " " + name + " = ([^;\\n]+);");
  std::smatch match;
  if (!std::regex_search(text, match, declaration)) return std::nullopt;
  return match[2].str();
}

TEST(ShaderConstants, PiRoundsToTheFloatPi) {
  const auto pi = literalOf(constantsFile(), "float", "PI");
  ASSERT_TRUE(pi) << "constants.glsl defines no `const float PI = ...;`";
  EXPECT_EQ(std::strtof(pi->c_str(), nullptr), std::numbers::pi_v<float>) << *pi;
}

// Equal as doubles, so equal as the floats the shader rounds them to.
TEST(ShaderConstants, CutoffConstantsAreTheGdCsfOnes) {
  const std::string text = constantsFile();
  const auto e1 = literalOf(text, "float", "FOVEA_FOVEAL_CUTOFF_CPD");
  const auto e2 = literalOf(text, "float", "FOVEA_HALF_CUTOFF_ECCENTRICITY_DEG");
  ASSERT_TRUE(e1 && e2) << "constants.glsl lacks E1 or E2";
  EXPECT_EQ(std::strtod(e1->c_str(), nullptr), foveation::kFovealCutoffCpd) << *e1;
  EXPECT_EQ(std::strtod(e2->c_str(), nullptr), foveation::kHalfCutoffEccentricityDeg) << *e2;
}

TEST(ShaderConstants, MaxSamplesIsEveryCppBound) {
  const auto samples = literalOf(constantsFile(), "int", "FOVEA_MAX_SAMPLES");
  ASSERT_TRUE(samples) << "constants.glsl defines no `const int FOVEA_MAX_SAMPLES = ...;`";
  const int glsl = std::stoi(*samples);
  EXPECT_EQ(glsl, foveation::kMaxSamples);
  EXPECT_EQ(glsl, foveation::kMaxThresholds);  // foveaTan2Thresholds' length
  EXPECT_EQ(glsl, ao::maxSsaoKernelSize);      // ssaoKernel's length
  EXPECT_EQ(glsl, ao::gtaoMaxSamples);         // gtaoWork's clamp
}

// The literals are spelled in constants.glsl only: a shader that writes one
// out again would escape the tests above.
TEST(ShaderConstants, NoOtherShaderSpellsTheLiterals) {
  const std::regex literal("3\\.14159|43\\.1\\b|3\\.118");
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kShaders)) {
    if (!entry.is_regular_file() || entry.path().filename() == "constants.glsl") continue;
    ++files;
    auto text = core::readTextFile(entry.path());
    ASSERT_TRUE(text) << text.error().message;
    EXPECT_FALSE(std::regex_search(*text, literal)) << entry.path() << " spells a constant";
  }
  EXPECT_GT(files, 10) << "found too few shaders under " << kShaders;
}

}  // namespace
}  // namespace fovea
