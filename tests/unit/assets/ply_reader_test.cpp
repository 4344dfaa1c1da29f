// fovea's PLY reader (ply_header.cpp, ply_reader.cpp) through readMeshBytes:
// hand-written files in each encoding give the listed vertices and faces,
// skipping the properties and elements fovea does not use by their declared
// types; every broken record is refused naming its line (ASCII) or byte
// (binary). Expected values are worked out from the files by hand.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tools/assets/mesh_reader.hpp"

namespace fovea::assets {
namespace {

using ::testing::HasSubstr;

// Lines 1-9 of every small ASCII case: three vertices, one face; the body
// starts on line 10.
const std::string kTriangleHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";

// A vertex element with a colour and a list on each vertex, a face element
// with a property after its indices, and an edge element with a list: all
// but x, y, z and vertex_indices must be skipped by their types.
std::string richHeader(const std::string& format, const std::string& coordinate,
                       const std::string& countType, const std::string& indexType,
                       const std::string& indexName = "vertex_indices") {
  return "ply\nformat " + format + " 1.0\ncomment written by hand\nelement vertex 4\nproperty " +
         coordinate + " x\nproperty " + coordinate + " y\nproperty " + coordinate +
         " z\nproperty uchar red\nproperty list uchar float extra\nelement face 2\nproperty list " +
         countType + " " + indexType + " " + indexName +
         "\nproperty int flags\nelement edge 1\nproperty int vertex1\nproperty list ushort uint "
         "chain\nend_header\n";
}

void expectRichMesh(const core::Result<MeshSoup>& soup) {
  ASSERT_TRUE(soup) << soup.error().message;
  ASSERT_EQ(soup->positions.size(), 4u);
  EXPECT_EQ(soup->positions[0], glm::dvec3(0, 0, 0));
  EXPECT_EQ(soup->positions[1], glm::dvec3(1, 0, 0));
  EXPECT_EQ(soup->positions[2], glm::dvec3(0, 1, 0));
  EXPECT_EQ(soup->positions[3], glm::dvec3(1, 1, 0.5));
  ASSERT_EQ(soup->polygons.size(), 2u);
  EXPECT_EQ(soup->polygons[0], (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(soup->polygons[1], (std::vector<std::uint32_t>{1, 3, 2, 0}));
}

TEST(PlyReader, AsciiSkipsOtherPropertiesAndElementsByType) {
  const std::string body =
      "0 0 0 255 0\n1 0 0 255 2 0.5 0.5\n0 1 0 255 1 7\n1 1 0.5 255 0\n"
      "3 0 1 2 9\n4 1 3 2 0 -9\n0 3 1 2 3\n";
  expectRichMesh(readMeshBytes("rich.ply", richHeader("ascii", "float", "uchar", "int") + body));
  // CRLF line ends, blank lines and the other name of the index list.
  std::string crlf;
  for (const char c : richHeader("ascii", "double", "uchar", "uint", "vertex_index") + body) {
    if (c == '\n')
      crlf += "\r\n";
    else
      crlf += c;
  }
  expectRichMesh(readMeshBytes("crlf.ply", crlf + "\r\n"));
}

// Little- or big-endian bytes of a value of a PLY type.
class BinaryWriter {
 public:
  explicit BinaryWriter(bool bigEndian) : bigEndian_(bigEndian) {}
  void put(const std::string& type, double value) {
    if (type == "char")
      raw(static_cast<std::int8_t>(value));
    else if (type == "uchar")
      raw(static_cast<std::uint8_t>(value));
    else if (type == "short")
      raw(static_cast<std::int16_t>(value));
    else if (type == "ushort")
      raw(static_cast<std::uint16_t>(value));
    else if (type == "int")
      raw(static_cast<std::int32_t>(value));
    else if (type == "uint")
      raw(static_cast<std::uint32_t>(value));
    else if (type == "float")
      raw(static_cast<float>(value));
    else
      raw(value);
  }
  std::string bytes;

 private:
  template <typename T>
  void raw(T value) {
    char b[sizeof(T)];
    std::memcpy(b, &value, sizeof(T));
    if (bigEndian_ == (std::endian::native == std::endian::little)) std::reverse(b, b + sizeof(T));
    bytes.append(b, sizeof(T));
  }
  bool bigEndian_;
};

std::string richBinaryBody(bool bigEndian, const std::string& coordinate,
                           const std::string& countType, const std::string& indexType) {
  BinaryWriter w(bigEndian);
  const double vertices[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0.5}};
  const int extras[4] = {0, 2, 1, 0};
  for (int v = 0; v < 4; ++v) {
    for (const double c : vertices[v]) w.put(coordinate, c);
    w.put("uchar", 255);
    w.put("uchar", extras[v]);
    for (int k = 0; k < extras[v]; ++k) w.put("float", 0.5);
  }
  w.put(countType, 3);
  for (const int i : {0, 1, 2}) w.put(indexType, i);
  w.put("int", 9);
  w.put(countType, 4);
  for (const int i : {1, 3, 2, 0}) w.put(indexType, i);
  w.put("int", -9);
  w.put("int", 0);
  w.put("ushort", 3);
  for (const int i : {1, 2, 3}) w.put("uint", i);
  return w.bytes;
}

TEST(PlyReader, BinaryBothEndiansEveryCountAndIndexType) {
  for (const bool big : {false, true}) {
    const std::string format = big ? "binary_big_endian" : "binary_little_endian";
    for (const char* coordinate : {"float", "double"})
      for (const char* count : {"uchar", "ushort", "uint", "int", "char", "short"})
        for (const char* index : {"int", "uint", "ushort", "short", "uchar"}) {
          SCOPED_TRACE(format + " " + coordinate + " " + count + " " + index);
          expectRichMesh(
              readMeshBytes("rich.ply", richHeader(format, coordinate, count, index) +
                                            richBinaryBody(big, coordinate, count, index)));
        }
  }
}

void expectRefused(const std::string& name, const std::string& bytes, const std::string& expected) {
  auto soup = readMeshBytes(name, bytes);
  ASSERT_FALSE(soup) << expected;
  EXPECT_THAT(soup.error().message, HasSubstr(name + ": "));
  EXPECT_THAT(soup.error().message, HasSubstr(expected));
}

TEST(PlyReader, AsciiRecordsAreCheckedByLine) {
  const std::string vertices = "0 0 0\n1 0 0\n0 1 0\n";
  const std::pair<std::string, std::string> refused[] = {
      // Accepted and baked silently by OpenMesh's reader.
      {vertices + "255 0 1 2\n",
       "line 13: face 0 declares 255 vertex indices but the line holds 3 more words"},
      {vertices + "3 0 1 2 5\n", "line 13: face 0 has more words than its 1 properties take"},
      {vertices + "2 0 1\n",
       "line 13: face 0 list vertex_indices has a count of 2, expected at least 3"},
      {vertices + "256 0 1 2\n",
       "line 13: face 0 property vertex_indices is '256', expected a value of type uchar"},
      {vertices + "3 0 1 2.5\n",
       "line 13: face 0 property vertex_indices is '2.5', expected a value of type int"},
      {vertices + "3 0 1 5\n",
       "face 0 refers to vertex 5 (line 13), expected an index below the vertex count 3"},
      {vertices + "3 0 -1 2\n", "face 0 refers to vertex -1 (line 13)"},
      {"0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "line 11: vertex 1 ends before its property z"},
      {"0 0 x\n1 0 0\n0 1 0\n3 0 1 2\n",
       "line 10: vertex 0 property z is 'x', expected a value of type float"},
      {"0 0 0\n1e39 0 0\n0 1 0\n3 0 1 2\n", "line 11: vertex 1 property x is '1e39'"},
      {"0 0 0\n0 nan 0\n0 1 0\n3 0 1 2\n",
       "vertex 1 (line 11) is (0, nan, 0), expected finite coordinates"},
      {"0 0 0\n0 0 inf\n0 1 0\n3 0 1 2\n", "vertex 1 (line 11) is (0, 0, inf)"},
      {vertices, "file ends after 0 of its 1 faces (truncated)"},
      {"0 0 0\n1 0 0\n", "file ends after 2 of its 3 vertices (truncated)"},
      {vertices + "3 0 1 2\n3 0 1 2\n", "line 14: a record after the last one the header declares"},
  };
  for (const auto& [body, expected] : refused) {
    SCOPED_TRACE(body);
    expectRefused("refused.ply", kTriangleHeader + body, expected);
  }
}

TEST(PlyReader, HeadersWithoutPositionsOrIndicesAreRefusedByLine) {
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  std::string noZ = kTriangleHeader;
  noZ.replace(noZ.find("property float z"), 16, "property float w");
  expectRefused("refused.ply", noZ + body,
                "PLY header line 3: element vertex has no scalar property 'z'");
  std::string floatIndices = kTriangleHeader;
  floatIndices.replace(floatIndices.find("uchar int"), 9, "uchar float");
  expectRefused("refused.ply", floatIndices + body,
                "PLY header line 7: element face has no list of integers named vertex_indices");
  std::string floatCount = kTriangleHeader;
  floatCount.replace(floatCount.find("uchar int"), 9, "float int");
  expectRefused("refused.ply", floatCount + body,
                "PLY header line 8: expected a list whose count type is an integer type");
  expectRefused("refused.ply",
                "ply\nformat ascii 1.0\nelement vertex 3\nelement face 1\n"
                "property list uchar int vertex_indices\nend_header\n" +
                    body,
                "PLY header line 4: expected a property line for the element before");
  std::string twice = kTriangleHeader;
  twice.replace(twice.find("property float z"), 16, "property float y");
  expectRefused("refused.ply", twice + body,
                "PLY header line 6: expected each property of an element once");
}

// The little-endian triangle of kTriangleHeader: 36 bytes of vertices, then
// the face's count byte and three 4-byte indices (49 bytes in all).
std::string binaryTriangle(float nanAt = 0) {
  BinaryWriter w(false);
  const float vertices[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  for (int k = 0; k < 9; ++k)
    w.put("float", k == 4 && nanAt != 0 ? std::numeric_limits<float>::quiet_NaN() : vertices[k]);
  w.put("uchar", 3);
  for (const int i : {0, 1, 2}) w.put("int", i);
  return w.bytes;
}

TEST(PlyReader, BinaryRecordsAreCheckedByByte) {
  std::string header = kTriangleHeader;
  header.replace(header.find("ascii"), 5, "binary_little_endian");
  const std::size_t h = header.size();
  ASSERT_TRUE(readMeshBytes("good.ply", header + binaryTriangle()));

  expectRefused("refused.ply", header + binaryTriangle(1),
                "vertex 1 (byte " + std::to_string(h + 12) + ") is (1, nan, 0)");
  expectRefused("refused.ply", header + binaryTriangle().substr(0, 45),
                "byte " + std::to_string(h + 36) +
                    ": face 0 declares 3 vertex indices but only 8 bytes remain (truncated)");
  expectRefused("refused.ply", header + binaryTriangle().substr(0, 30),
                "element vertex declares 3 records of at least 12 bytes, more than the 30 bytes");
  expectRefused(
      "refused.ply", header + binaryTriangle() + "\n",
      "byte " + std::to_string(h + 49) + ": 1 bytes after the last record the header declares");
  std::string wrongCount = header;
  wrongCount.replace(wrongCount.find("vertex 3"), 8, "vertex 9");
  expectRefused("refused.ply", wrongCount + binaryTriangle(),
                "PLY header line 3: element vertex declares 9 records of at least 12 bytes");

  std::string signedCount = header;
  signedCount.replace(signedCount.find("uchar int"), 9, "char int");
  std::string negative = binaryTriangle();
  negative[36] = static_cast<char>(-1);
  expectRefused("refused.ply", signedCount + negative,
                "byte " + std::to_string(signedCount.size() + 36) +
                    ": face 0 list vertex_indices has a count of -1");
  std::string outside = binaryTriangle();
  outside[45] = 7;  // the last index, little-endian
  expectRefused("refused.ply", header + outside,
                "face 0 refers to vertex 7 (byte " + std::to_string(h + 45) + ")");
}

// A face element before the vertices: its indices can only be checked once
// all is read, by mesh_reader's last check.
TEST(PlyReader, FacesBeforeVerticesAreCheckedAfterwards) {
  const std::string header =
      "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  auto good = readMeshBytes("first.ply", header + "3 2 1 0\n0 0 0\n1 0 0\n0 1 0\n");
  ASSERT_TRUE(good) << good.error().message;
  EXPECT_EQ(good->polygons[0], (std::vector<std::uint32_t>{2, 1, 0}));
  expectRefused("first.ply", header + "3 2 1 3\n0 0 0\n1 0 0\n0 1 0\n",
                "face 0 refers to vertex 3, expected an index below the vertex count 3");
}

}  // namespace
}  // namespace fovea::assets
