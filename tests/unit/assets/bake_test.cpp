// `fovea bake` on an icosphere the test writes: cleaning counts, decimation to
// the target, unit normals, the bounding box, axes and scale; and the command
// line's errors. The reading of mesh files (missing, truncated and garbage
// inputs, gzip, OFF) is mesh_file_test.cpp's.
#include "tools/assets/bake.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "engine/core/file.hpp"
#include "glb_reading.hpp"
#include "icosphere_ply.hpp"
#include "temp_dir_test.hpp"
#include "tools/assets/mesh_reader.hpp"

namespace fovea::assets {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

class BakeTest : public TempDirTest {
 protected:
  BakeTest() : TempDirTest("fovea_bake_test_") {}
};

// The bounding box of the sphere's own vertices, worked out from the input.
void sphereBounds(glm::dvec3& lo, glm::dvec3& hi) {
  const auto sphere = testing::icosphere(3);
  lo = hi = sphere.vertices[0];
  for (const auto& v : sphere.vertices) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
}

void expectBoundsWithinOnePercent(const testing::ReadNode& node, glm::dvec3 lo, glm::dvec3 hi) {
  glm::dvec3 outLo = glm::dvec3(node.positions[0]), outHi = outLo;
  for (const auto& p : node.positions) {
    outLo = glm::min(outLo, glm::dvec3(p));
    outHi = glm::max(outHi, glm::dvec3(p));
  }
  const glm::dvec3 tolerance = 0.01 * (hi - lo);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(outLo[a], lo[a], tolerance[a]) << "axis " << a;
    EXPECT_NEAR(outHi[a], hi[a], tolerance[a]) << "axis " << a;
  }
}

TEST_F(BakeTest, CleansDecimatesAndWritesUnitNormals) {
  const auto input =
      write("sphere.ply", testing::asciiPly(testing::plantFaults(testing::icosphere(3))));
  BakeOptions options;
  options.input = input;
  options.output = dir_ / "sphere.glb";
  options.targetTriangles = 600;
  auto report = bakeMeshFile(options);
  ASSERT_TRUE(report) << report.error().message;

  const testing::PlantedFaults planted;
  EXPECT_EQ(report->cleaning.inputVertices, 642u + 3u);
  EXPECT_EQ(report->cleaning.inputTriangles, 1280u + 6u);
  EXPECT_EQ(report->cleaning.degenerateTriangles, static_cast<std::size_t>(planted.degenerate));
  EXPECT_EQ(report->cleaning.duplicateTriangles, static_cast<std::size_t>(planted.duplicate));
  EXPECT_EQ(report->cleaning.nonManifoldTriangles, static_cast<std::size_t>(planted.nonManifold));
  EXPECT_EQ(report->cleaning.unreferencedVertices, static_cast<std::size_t>(planted.unreferenced));
  EXPECT_EQ(report->cleaning.outputTriangles, 1280u);
  EXPECT_EQ(report->cleaning.outputVertices, 642u);

  const auto glb = testing::readGlb(options.output.string());
  ASSERT_TRUE(glb.ok) << glb.error;
  ASSERT_EQ(glb.nodes.size(), 1u);
  EXPECT_EQ(glb.nodes[0].name, "sphere");
  EXPECT_LE(glb.triangleCount(), 600u);
  EXPECT_GE(glb.triangleCount(), 540u);
  EXPECT_EQ(glb.triangleCount(), report->trianglesOut);
  for (std::size_t i = 0; i < glb.nodes[0].normals.size(); ++i) {
    const glm::vec3 n = glb.nodes[0].normals[i], p = glb.nodes[0].positions[i];
    EXPECT_NEAR(glm::length(n), 1.0f, 1e-4f) << "normal " << i;
    // On a sphere the outward normal is the direction from the centre.
    EXPECT_GT(glm::dot(n, glm::normalize(p)), 0.95f) << "normal " << i;
  }
  glm::dvec3 lo, hi;
  sphereBounds(lo, hi);
  expectBoundsWithinOnePercent(glb.nodes[0], lo, hi);
}

TEST_F(BakeTest, CommandLineTurnsZUpToYUpAndScales) {
  const auto input =
      write("sphere.ply", testing::binaryPly(testing::plantFaults(testing::icosphere(3))));
  const auto output = dir_ / "sphere.glb";
  const std::string command = std::string(FOVEA_CLI) + " bake " + input.string() + " --out " +
                              output.string() + " --up z --scale 2 > " +
                              (dir_ / "stdout.txt").string();
  ASSERT_EQ(std::system(command.c_str()), 0);
  const auto printed = core::readTextFile(dir_ / "stdout.txt");
  ASSERT_TRUE(printed);
  EXPECT_THAT(*printed, HasSubstr("1286 triangles"));
  EXPECT_THAT(*printed, HasSubstr("3 degenerate, 2 duplicate, 1 non-manifold"));
  EXPECT_THAT(*printed, HasSubstr("1280 triangles, 642 vertices"));
  EXPECT_THAT(*printed, HasSubstr("bounds"));
  EXPECT_THAT(*printed, HasSubstr("time"));

  const auto glb = testing::readGlb(output.string());
  ASSERT_TRUE(glb.ok) << glb.error;
  EXPECT_EQ(glb.triangleCount(), 1280u);  // no target: no decimation
  glm::dvec3 lo, hi;
  sphereBounds(lo, hi);
  // z up to y up is (x, y, z) -> (x, z, -y), then times 2.
  expectBoundsWithinOnePercent(glb.nodes[0], 2.0 * glm::dvec3(lo.x, lo.z, -hi.y),
                               2.0 * glm::dvec3(hi.x, hi.z, -lo.y));
}

TEST_F(BakeTest, CommandLineReportsErrorsAndFailsWithoutCrashing) {
  const std::string err = (dir_ / "stderr.txt").string();
  const std::string missing = std::string(FOVEA_CLI) + " bake " + (dir_ / "gone.ply").string() +
                              " --out " + (dir_ / "x.glb").string() + " 2> " + err;
  EXPECT_EQ(WEXITSTATUS(std::system(missing.c_str())), 1);
  EXPECT_THAT(*core::readTextFile(err), HasSubstr("gone.ply: file not found"));

  const std::string badUp = std::string(FOVEA_CLI) + " bake in.ply --out x.glb --up x 2> " + err;
  EXPECT_EQ(WEXITSTATUS(std::system(badUp.c_str())), 1);
  EXPECT_THAT(*core::readTextFile(err), HasSubstr("--up: expected y or z"));
  EXPECT_FALSE(fs::exists(dir_ / "x.glb"));
}

}  // namespace
}  // namespace fovea::assets
