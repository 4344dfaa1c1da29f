// The generated cathedral: same seed, same bytes; closed solids wound
// outwards; no degenerate triangles; normals on the side of the face's
// winding; about 80,000 triangles; the layout docs/cathedral.md promises.
#include "tools/assets/cathedral.hpp"

#include <cmath>
#include <map>
#include <tuple>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "glb_reading.hpp"

namespace fovea::assets {
namespace {

glm::dvec3 at(const TriMesh& mesh, OpenMesh::VertexHandle vh) {
  const auto& p = mesh.point(vh);
  return {p[0], p[1], p[2]};
}

class CathedralTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto model = generateCathedral({});
    ASSERT_TRUE(model) << model.error().message;
    model_ = new CathedralModel(std::move(*model));
    auto bytes = scene::encodeGlb(toExportScene(*model_));
    ASSERT_TRUE(bytes) << bytes.error().message;
    bytes_ = new std::string(std::move(*bytes));
    glb_ = new testing::ReadGlb(testing::readGlbBytes(*bytes_));
    ASSERT_TRUE(glb_->ok) << glb_->error;
  }
  static void TearDownTestSuite() {
    delete model_;
    delete bytes_;
    delete glb_;
  }
  static CathedralModel* model_;
  static std::string* bytes_;
  static testing::ReadGlb* glb_;
};
CathedralModel* CathedralTest::model_ = nullptr;
std::string* CathedralTest::bytes_ = nullptr;
testing::ReadGlb* CathedralTest::glb_ = nullptr;

TEST_F(CathedralTest, SameSeedGivesSameBytesAndAnotherSeedDiffers) {
  auto again = generateCathedral({});
  ASSERT_TRUE(again);
  EXPECT_EQ(*scene::encodeGlb(toExportScene(*again)), *bytes_);
  auto other = generateCathedral({.seed = 2});
  ASSERT_TRUE(other);
  EXPECT_NE(*scene::encodeGlb(toExportScene(*other)), *bytes_);
}

TEST_F(CathedralTest, TriangleCountIsWithinTwentyPercentOf80000) {
  EXPECT_GE(glb_->triangleCount(), 64000u);
  EXPECT_LE(glb_->triangleCount(), 96000u);
}

// Outward-consistent, defined: every solid is closed (each edge has a face
// on both sides, met in opposite directions) and encloses a positive signed
// volume, i.e. its faces wind counter-clockwise seen from outside.
TEST_F(CathedralTest, EverySolidIsClosedWithPositiveVolume) {
  std::size_t solids = 0;
  for (const auto& part : model_->parts) {
    for (std::size_t s = 0; s < part.solids.size(); ++s, ++solids) {
      const auto& mesh = part.solids[s];
      std::map<std::pair<int, int>, int> directed;
      double sixVolume = 0.0;
      for (const auto fh : mesh.faces()) {
        std::vector<OpenMesh::VertexHandle> v;
        for (const auto vh : mesh.fv_range(fh)) v.push_back(vh);
        ASSERT_EQ(v.size(), 3u);
        for (int k = 0; k < 3; ++k) ++directed[{v[k].idx(), v[(k + 1) % 3].idx()}];
        sixVolume += glm::dot(at(mesh, v[0]), glm::cross(at(mesh, v[1]), at(mesh, v[2])));
      }
      for (const auto& [edge, count] : directed) {
        ASSERT_EQ(count, 1) << part.name << " solid " << s;
        ASSERT_EQ(directed.count({edge.second, edge.first}), 1u)
            << part.name << " solid " << s << " is open";
      }
      EXPECT_GT(sixVolume / 6.0, 0.0) << part.name << " solid " << s;
    }
  }
  EXPECT_GT(solids, 500u);
}

TEST_F(CathedralTest, NoDegenerateTrianglesAndNormalsAgreeWithWinding) {
  for (const auto& node : glb_->nodes) {
    for (std::size_t t = 0; t + 2 < node.indices.size(); t += 3) {
      const glm::dvec3 a(node.positions[node.indices[t]]), b(node.positions[node.indices[t + 1]]),
          c(node.positions[node.indices[t + 2]]);
      const glm::dvec3 cross = glm::cross(b - a, c - a);
      ASSERT_GT(glm::length(cross), 1e-10) << node.name << " triangle " << t / 3;
      const glm::dvec3 faceNormal = glm::normalize(cross);
      for (int k = 0; k < 3; ++k) {
        const glm::dvec3 n(node.normals[node.indices[t + k]]);
        ASSERT_NEAR(glm::length(n), 1.0, 1e-4);
        ASSERT_GT(glm::dot(n, faceNormal), 0.0) << node.name << " triangle " << t / 3;
      }
    }
  }
}

TEST_F(CathedralTest, LayoutMatchesTheDocumentedCoordinates) {
  glm::dvec3 lo(1e9), hi(-1e9);
  for (const auto& node : glb_->nodes)
    for (const auto& p : node.positions) {
      lo = glm::min(lo, glm::dvec3(p));
      hi = glm::max(hi, glm::dvec3(p));
    }
  // 16.6 m wide outside, entrance facade out to z = 0.8, apse to about -38.4.
  EXPECT_NEAR(lo.x, -8.3, 1e-4);
  EXPECT_NEAR(hi.x, 8.3, 1e-4);
  EXPECT_NEAR(hi.z, 0.8, 1e-4);
  EXPECT_LT(lo.z, -38.3);
  const auto* floor = glb_->node("floor");
  ASSERT_NE(floor, nullptr);
  float floorTop = -1e9f;
  for (const auto& p : floor->positions) floorTop = std::max(floorTop, p.y);
  EXPECT_FLOAT_EQ(floorTop, 0.0f);
  // The central aisle between the pews stays free: no pew or book at |x| < 0.8.
  for (const auto& node : glb_->nodes) {
    if (node.name.rfind("pew_", 0) != 0 && node.name != "hymn_books") continue;
    for (const auto& p : node.positions) ASSERT_GE(std::abs(p.x), 0.8f - 1e-4f) << node.name;
  }
  // The nave vault's inner crown is 12 + 3.65 m above the floor.
  const auto* vault = glb_->node("nave_vault");
  ASSERT_NE(vault, nullptr);
  float lowestAtCentre = 1e9f;
  for (const auto& p : vault->positions)
    if (std::abs(p.x) < 1e-4f) lowestAtCentre = std::min(lowestAtCentre, p.y);
  EXPECT_NEAR(lowestAtCentre, 15.65f, 1e-4f);
}

TEST_F(CathedralTest, CandlesAndLampsAreNamedNodesWithPointLights) {
  for (int i = 0; i < 6; ++i) {
    const std::string name = "candle_altar_" + std::to_string(i);
    EXPECT_NE(glb_->node(name), nullptr) << name;
    EXPECT_NE(glb_->node(name + "_flame"), nullptr) << name;
  }
  for (int i = 0; i < 4; ++i) EXPECT_NE(glb_->node("candle_stand_" + std::to_string(i)), nullptr);
  for (int i = 0; i < 5; ++i) EXPECT_NE(glb_->node("lamp_nave_" + std::to_string(i)), nullptr);
  ASSERT_EQ(glb_->lights.size(), 15u);
  for (const auto& light : glb_->lights) {
    EXPECT_EQ(light.type, "point");
    EXPECT_GT(light.intensity, 0.0);
    EXPECT_EQ(light.name.rfind("light_", 0), 0u);
    EXPECT_NE(glb_->node(light.name.substr(6)), nullptr) << light.name;
  }
  // Altar candles stand on the altar cloth (1.62 m) above z = -34.25.
  for (const auto& light : glb_->lights) {
    if (light.name.rfind("light_candle_altar_", 0) != 0) continue;
    EXPECT_NEAR(light.position.z, -34.25f, 1e-4f);
    EXPECT_GT(light.position.y, 1.62f + 0.24f + 0.18f);
  }
  EXPECT_EQ(glb_->materialCount, 9u);
}

TEST(CathedralOptionsTest, DetailOutsideItsRangeIsAnError) {
  auto result = generateCathedral({.seed = 1, .detail = 0.0});
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message, ::testing::HasSubstr("--detail"));
}

}  // namespace
}  // namespace fovea::assets
