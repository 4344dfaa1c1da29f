// fovea's STL reader (stl_reader.cpp) through readMeshBytes: two triangles
// sharing an edge, binary (also with a header that starts with "solid") and
// ASCII, read as four shared vertices; wrong sizes and broken statements are
// refused naming the byte or line. Expected values are worked out by hand.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/assets/mesh_reader.hpp"

namespace fovea::assets {
namespace {

using ::testing::HasSubstr;

// (0,0,0) (1,0,0) (0,1,0), then (1,0,0) (1,1,0) (-0,1,0): -0 is the same
// point as 0, so the second triangle shares two vertices with the first.
const float kCorners[2][3][3] = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                                 {{1, 0, 0}, {1, 1, 0}, {-0.0f, 1, 0}}};

template <typename T>
void append(std::string& out, T value) {  // little-endian on the machines fovea builds on
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof(T));
  out.append(b, sizeof(T));
}

std::string binaryStl(const std::string& title) {
  std::string out = title;
  out.resize(80, ' ');
  append<std::uint32_t>(out, 2);
  for (const auto& triangle : kCorners) {
    for (int k = 0; k < 3; ++k) append<float>(out, k == 2 ? 1.0f : 0.0f);  // the normal
    for (const auto& corner : triangle)
      for (const float c : corner) append<float>(out, c);
    append<std::uint16_t>(out, 0);
  }
  return out;
}

// Lines 1-16: the same two triangles as ASCII.
const std::string kAsciiFacets =
    "solid squares\n"
    "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n"
    "      vertex 0 1 0\n    endloop\n  endfacet\n"
    "  facet normal 0.0e+000 0 1\n    outer loop\n      vertex 1 0 0\n      vertex 1 1 0\n"
    "      vertex -0 1 0\n    endloop\n  endfacet\n";

void expectSquare(const core::Result<MeshSoup>& soup) {
  ASSERT_TRUE(soup) << soup.error().message;
  ASSERT_EQ(soup->positions.size(), 4u);
  EXPECT_EQ(soup->positions[0], glm::dvec3(0, 0, 0));
  EXPECT_EQ(soup->positions[1], glm::dvec3(1, 0, 0));
  EXPECT_EQ(soup->positions[2], glm::dvec3(0, 1, 0));
  EXPECT_EQ(soup->positions[3], glm::dvec3(1, 1, 0));
  ASSERT_EQ(soup->polygons.size(), 2u);
  EXPECT_EQ(soup->polygons[0], (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(soup->polygons[1], (std::vector<std::uint32_t>{1, 3, 2}));
}

TEST(StlReader, BinaryAndAsciiShareEqualCorners) {
  expectSquare(readMeshBytes("square.stl", binaryStl("made by hand")));
  // 184 bytes = 84 + 50 * 2: binary, though it starts like an ASCII file.
  expectSquare(readMeshBytes("solid.stl", binaryStl("solid exported by a CAD tool")));
  expectSquare(readMeshBytes("square.stl", kAsciiFacets + "endsolid squares\n"));
  // Two solids one after the other; the second repeats the first triangle.
  const std::size_t second = kAsciiFacets.find("  facet normal 0.0");
  const std::string firstFacet = kAsciiFacets.substr(14, second - 14);
  auto two = readMeshBytes(
      "two.stl", kAsciiFacets + "endsolid squares\nsolid more\n" + firstFacet + "endsolid more");
  ASSERT_TRUE(two) << two.error().message;
  EXPECT_EQ(two->positions.size(), 4u);
  EXPECT_EQ(two->polygons.size(), 3u);
}

void expectRefused(const std::string& bytes, const std::string& expected) {
  auto soup = readMeshBytes("refused.stl", bytes);
  ASSERT_FALSE(soup) << expected;
  EXPECT_THAT(soup.error().message, HasSubstr("refused.stl: "));
  EXPECT_THAT(soup.error().message, HasSubstr(expected));
}

TEST(StlReader, BinarySizesAndValuesAreChecked) {
  const std::string good = binaryStl("made by hand");
  expectRefused(good + "x",
                "binary STL declares 2 triangles (184 bytes: 84 + 50 per triangle) but the file "
                "has 185 bytes");
  expectRefused(good.substr(0, 183), "declares 2 triangles (184 bytes");
  expectRefused(good.substr(0, 10), "10 bytes, a binary STL needs at least 84");
  std::string huge = good;
  huge[83] = 0x7f;  // 2^30 + 2 triangles
  expectRefused(huge, "declares 2130706434 triangles");
  std::string nan = good;
  const float q = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan.data() + 84 + 50 + 12 + 12 + 4, &q, 4);  // triangle 1, corner 1, y
  expectRefused(nan, "byte 158: triangle 1 corner 1 is (1, nan, 0), expected finite coordinates");
  // A binary file whose header says "solid" but whose size is wrong is read
  // as ASCII, and the message says both.
  expectRefused(binaryStl("solid cut").substr(0, 150),
                "(read as ASCII STL since it starts with 'solid'; as a binary STL of 2 triangles "
                "it would be 184 bytes, not 150)");
}

TEST(StlReader, AsciiStatementsAreCheckedByLine) {
  const std::string facet =
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n";
  const std::pair<std::string, std::string> refused[] = {
      {"solid x\n" + facet + "vertex 1 1 1\nendloop\nendfacet\nendsolid x\n",
       "line 7: expected 'endloop' (a facet has 3 vertices), found 'vertex'"},
      {"solid x\n" + facet + "endloop\nendfacet\n",
       "file ends after line 8 with no 'endsolid' (truncated)"},
      {"solid x\n" + facet, "file ends after line 6 where ASCII STL needs 'endloop'"},
      {"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n",
       "line 4: expected 'vertex x y z' (a facet has 3), found 'vertex'"},
      {"solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0 inf 0\n",
       "line 5: facet 0 corner 1 is (0, inf, 0), expected finite coordinates"},
      {"solid x\nfacet normal 0 0\n", "line 2: expected 'facet normal i j k' or 'endsolid'"},
      {"solid x\nfacet normal 0 0 1\nouter\n", "line 3: expected 'outer loop', found 'outer'"},
      {"solid x\n" + facet + "endloop\nendfacet\nendsolid x\ntrailing words\n",
       "line 10: expected nothing or another 'solid' after 'endsolid', found 'trailing'"},
      {"solid x\nendsolid x\n", "contains 0 vertices and 0 faces, expected a mesh with faces"},
      {"facet normal 0 0 1\n",
       "binary STL needs at least 84 (header and triangle count) and an "
       "ASCII STL starts with 'solid'"},
  };
  for (const auto& [text, expected] : refused) {
    SCOPED_TRACE(text);
    expectRefused(text, expected);
  }
}

}  // namespace
}  // namespace fovea::assets
