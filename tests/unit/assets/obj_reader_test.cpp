// fovea's OBJ reader (obj_reader.cpp) through readMeshBytes: every corner
// form, relative indices, continuation lines and the statements it skips
// read as written by hand below; every malformed vertex, corner or index is
// refused naming its line.
#include <cstdint>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/assets/mesh_reader.hpp"

namespace fovea::assets {
namespace {

using ::testing::HasSubstr;

TEST(ObjReader, ReadsCornerFormsRelativeIndicesAndSkipsAttributes) {
  const std::string obj =
      "# a quad and a triangle\n"
      "mtllib scene.mtl\n"
      "o thing\n"
      "v 0 0 0\n"
      "v 1 0 0\n"
      "v 1 1 0 1.0\n"          // x y z w
      "v 0 1 0 0.5 0.5 0.5\n"  // x y z r g b
      "vt 0 0\nvt 1 0\nvt 1 1\n"
      "vn 0 0 1\n"
      "g group\nusemtl stone\ns off\n"
      "f 1/1/1 2/2/1 3/3/1 4//1\n"
      "f -4 -3 \\\n  -2   # continued\n"
      "f 4/1 1/2 3/3\n"
      "l 1 2\n";
  for (const bool crlf : {false, true}) {
    std::string text;
    for (const char c : obj) {
      if (c == '\n' && crlf) text += '\r';
      text += c;
    }
    auto soup = readMeshBytes("good.obj", text);
    ASSERT_TRUE(soup) << soup.error().message;
    ASSERT_EQ(soup->positions.size(), 4u);
    EXPECT_EQ(soup->positions[2], glm::dvec3(1, 1, 0));
    EXPECT_EQ(soup->positions[3], glm::dvec3(0, 1, 0));
    ASSERT_EQ(soup->polygons.size(), 3u);
    EXPECT_EQ(soup->polygons[0], (std::vector<std::uint32_t>{0, 1, 2, 3}));
    EXPECT_EQ(soup->polygons[1], (std::vector<std::uint32_t>{0, 1, 2}));
    EXPECT_EQ(soup->polygons[2], (std::vector<std::uint32_t>{3, 0, 2}));
  }
}

TEST(ObjReader, MalformedRecordsAreRefusedByLine) {
  const std::string three = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";  // lines 1-3
  const std::pair<std::string, std::string> refused[] = {
      {three + "f 0 1 2\n", "line 4: face corner '0' has vertex index 0; OBJ indices start at 1"},
      {three + "vt 0 0\nvn 0 0 1\nf 1/1/1/1 2//1 3/1\n",
       "line 6: face corner '1/1/1/1' is not v, v/vt, v//vn or v/vt/vn"},
      {three + "f 1 2 4\n",
       "line 4: face corner '4' refers to vertex 4, but 3 vertices are defined above it"},
      {three + "f -4 1 2\n", "line 4: face corner '-4' refers to vertex -4, but 3 vertices"},
      {"v 0 0 0\nf 1 2 3\nv 1 0 0\nv 0 1 0\n",
       "line 2: face corner '2' refers to vertex 2, but 1 vertex is defined above it"},
      {three + "vt 0 0\nf 1/2 2/1 3/1\n",
       "line 5: face corner '1/2' refers to texture coordinate 2, but 1 texture coordinate is"},
      {three + "f 1//1 2//1 3//1\n",
       "line 4: face corner '1//1' refers to normal 1, but 0 normals"},
      {three + "f 1/0 2 3\n", "line 4: face corner '1/0' has texture coordinate index 0"},
      {three + "f 1/ 2/ 3/\n", "line 4: face corner '1/' is not v, v/vt"},
      {three + "f /11/ 12/1/1 3/1/1\n", "line 4: face corner '/11/' is not v"},
      {three + "f 1 2 x\n", "line 4: face corner 'x' is not v"},
      {three + "f 1 99999999999999999999 3\n", "line 4: face corner '99999999999999999999'"},
      {three + "f 1 2\n", "line 4: face has 2 corners, expected at least 3"},
      {three + "f 1 \\\n 2 \\\n 9\n", "line 4: face corner '9' refers to vertex 9"},
      {"v 0 0 0\nv 0 nan 0\n", "line 2: vertex 2 is (0, nan, 0), expected finite coordinates"},
      {"v 0 0\n", "line 1: vertex has 2 numbers; expected x y z, x y z w or x y z r g b"},
      {"v 0 0 0 1 1\n", "line 1: vertex has 5 numbers"},
      {"v 0 0 x\n", "line 1: vertex number 3 is 'x', expected a number"},
      {three + "curv 0 1 1 2\n", "line 4: 'curv' is free-form geometry"},
      {three + "frobnicate 1\n", "line 4: unknown statement 'frobnicate'"},
      {three, "contains 3 vertices and 0 faces, expected a mesh with faces"},
  };
  for (const auto& [text, expected] : refused) {
    SCOPED_TRACE(text);
    auto soup = readMeshBytes("refused.obj", text);
    ASSERT_FALSE(soup);
    EXPECT_THAT(soup.error().message, HasSubstr("refused.obj: "));
    EXPECT_THAT(soup.error().message, HasSubstr(expected));
  }
}

}  // namespace
}  // namespace fovea::assets
