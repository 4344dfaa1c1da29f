// readMeshFile (tools/assets/mesh_reader.hpp), what `fovea bake` reads: a
// gzip-compressed PLY, the errors for missing, truncated and garbage inputs,
// fovea's OFF reader, refused PLY headers, indices and NaN. No bake, no
// command line: these also run in the asan-parsers build (README,
// "Sanitizers"), which builds the readers but not `fovea`.
#include <cmath>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <zlib.h>

#include "engine/core/file.hpp"
#include "icosphere_ply.hpp"
#include "temp_dir_test.hpp"
#include "tools/assets/mesh_reader.hpp"

namespace fovea::assets {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

class MeshFileTest : public TempDirTest {
 protected:
  MeshFileTest() : TempDirTest("fovea_mesh_file_test_") {}
};

TEST_F(MeshFileTest, ReadsGzipCompressedPly) {
  const std::string ply = testing::asciiPly(testing::icosphere(2));
  const auto path = dir_ / "sphere.ply.gz";
  gzFile file = gzopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  ASSERT_EQ(gzwrite(file, ply.data(), static_cast<unsigned>(ply.size())),
            static_cast<int>(ply.size()));
  gzclose(file);
  auto soup = readMeshFile(path);
  ASSERT_TRUE(soup) << soup.error().message;
  EXPECT_EQ(soup->positions.size(), 162u);
  EXPECT_EQ(soup->polygons.size(), 320u);

  // The same file cut short is reported as truncated.
  const auto bytes = core::readTextFile(path);
  const auto cut = write("cut.ply.gz", bytes->substr(0, bytes->size() / 2));
  auto truncated = readMeshFile(cut);
  ASSERT_FALSE(truncated);
  EXPECT_THAT(truncated.error().message, HasSubstr("cut.ply.gz"));
  EXPECT_THAT(truncated.error().message, HasSubstr("truncated"));
}

TEST_F(MeshFileTest, MissingFileIsAnErrorNamingIt) {
  auto result = readMeshFile(dir_ / "nowhere.ply");
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message, HasSubstr("nowhere.ply: file not found"));
}

TEST_F(MeshFileTest, TruncatedPlyIsAnError) {
  const std::string ascii = testing::asciiPly(testing::icosphere(2));
  auto cutAscii = readMeshFile(write("cut_ascii.ply", ascii.substr(0, ascii.size() * 6 / 10)));
  ASSERT_FALSE(cutAscii);
  EXPECT_THAT(cutAscii.error().message, HasSubstr("cut_ascii.ply"));

  const std::string binary = testing::binaryPly(testing::icosphere(2));
  auto cutBinary = readMeshFile(write("cut_binary.ply", binary.substr(0, binary.size() * 6 / 10)));
  ASSERT_FALSE(cutBinary);
  EXPECT_THAT(cutBinary.error().message, HasSubstr("cut_binary.ply"));
}

TEST_F(MeshFileTest, GarbageInputsAreErrors) {
  std::string noise;
  for (int i = 0; i < 4096; ++i) noise.push_back(static_cast<char>((i * 7919 + 13) % 251));
  for (const char* name : {"noise.ply", "noise.obj", "noise.off", "noise.stl", "noise.ply.gz"}) {
    auto result = readMeshFile(write(name, noise));
    ASSERT_FALSE(result) << name;
    EXPECT_THAT(result.error().message, HasSubstr(name));
  }
  auto unsupported = readMeshFile(write("mesh.xyz", "1 2 3\n"));
  ASSERT_FALSE(unsupported);
  EXPECT_THAT(unsupported.error().message, HasSubstr("extension '.xyz' is not supported"));
}

// fovea's OFF reader (off_reader.hpp): the variants, comments and counts on
// the keyword line pass; every malformed record is refused by line (each of
// these made OpenMesh's reader misread the counts: 0 vertices read, or a
// loop of seconds).
TEST_F(MeshFileTest, OffFilesAreReadOrRefusedByLine) {
  const std::string body =
      "0 0 0 9 9 9 9\n1 0 0 9 9 9 9\n0 1 0 9 9 9 9\n0 0 1 9 9 9 9\n"
      "3 0 2 1\n3 0 1 3\n3 0 3 2  # a comment\n3 1 2 3 0.5 0.5 0.5\n";
  for (const std::string header :
       {"COFF\r\n4 4 6\n", "# made by hand\nNOFF\n# counts\n4 4 6\n", "COFF 4 4\n"}) {
    auto read = readMeshFile(write("read.off", header + body));
    ASSERT_TRUE(read) << header << read.error().message;
    EXPECT_EQ(read->positions.size(), 4u);
    EXPECT_EQ(read->polygons.size(), 4u);
    EXPECT_EQ(read->positions[1], glm::dvec3(1, 0, 0));
  }

  const std::pair<std::string, const char*> refused[] = {
      {"\x12OFF\n4 4 6\n", "line 1: '\x12OFF' is not an OFF keyword"},
      {"XOFF\n4 4 6\n", "is not an OFF keyword"},
      {"4OFF\n4 4 6\n", "more than 3 dimensions"},
      {"OFF BINARY\n", "binary OFF is not supported"},
      {"OFF\n", "ends before its vertex and face counts"},
      {"OFF\n4 x 6\n", "line 2: expected the vertex, face and edge counts"},
      {"OFF\n4\n", "found only one number"},
      {"OFF\n4 4 6\n0 0 0\n1 0\n", "line 4: vertex 1 needs three numbers"},
      {"OFF\n4 41\n3 \n3 0 2 3\n 6\n0 0 0\n1 0 0\n01 0\n0 0 1\n-3 \n3 0 2 3\n",
       "line 3: vertex 0 needs three numbers"},
      {"OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n", "line 6: face 0 starts with '-3'"},
      {"OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n", "(the line has 3 more words)"},
      {"OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 x\n", "face 0 corner 2 is 'x'"},
      {"OFF\n3 2\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "file ends after 1 of its 2 faces"},
      {"OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n", "line 7: more records than"},
      {"OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "refers to vertex 7"},
  };
  for (const auto& [text, expected] : refused) {
    auto result = readMeshFile(write("refused.off", text));
    ASSERT_FALSE(result) << text;
    EXPECT_THAT(result.error().message, HasSubstr("refused.off: "));
    EXPECT_THAT(result.error().message, HasSubstr(expected)) << text;
  }
}

// PLY headers OpenMesh's reader loops on (found by fuzz_mesh) are refused by line.
TEST_F(MeshFileTest, PlyHeaderWithoutAValidFormatOrVerticesIsRefused) {
  const std::string faces = "element face 1\nproperty list uchar int vertex_indices\n";
  const std::pair<std::string, const char*> refused[] = {
      {"ply\nformat binary_little_endian erty list uchar int vertex_indices\nend_header\n",
       "line 2: expected one \"format ascii|binary_little_endian|binary_big_endian 1.0\""},
      {"ply\nformat ascii 2.0\n" + faces + "end_header\n", "line 2: expected one \"format"},
      {"ply\nformat ascii 1.0\nformat ascii 1.0\n", "line 3: expected one \"format"},
      {"ply\n" + faces + "end_header\n", "expected a format line before end_header"},
      {"ply\nformat ascii 1.0\n" + faces + "end_header\n",
       "expected an element vertex line before end_header"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty flat oz\n",
       "line 4: expected after an element line, \"property TYPE NAME\""},
      {"ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int(vertex_indices\n",
       "line 4: expected after an element line"},
      {"ply\nformat ascii 1.0\nproperty float x\n", "line 3: expected after an element line"},
      {"ply\nformat ascii 1.0\nelement vertex 3 2\n", "line 3: expected element NAME COUNT"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nelement vertex 4\n",
       "line 4: expected each element once"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nelement edge "
       "99999999999999999999999\nproperty int a\n" +
           faces + "end_header\n",
       "an element of 18446744073709551615 items besides its vertices and faces, more than"},
  };
  for (const auto& [header, expected] : refused) {
    auto result = readMeshFile(write("refused.ply", header + "3 0 1 2\n"));
    ASSERT_FALSE(result) << header;
    EXPECT_THAT(result.error().message, HasSubstr("refused.ply: "));
    EXPECT_THAT(result.error().message, HasSubstr(expected)) << header;
  }
}

TEST_F(MeshFileTest, IndexPastTheVerticesAndNanAreErrors) {
  auto mesh = testing::icosphere(1);
  mesh.faces[5] = {0, 1, 9999};
  auto index = readMeshFile(write("index.ply", testing::binaryPly(mesh)));
  ASSERT_FALSE(index);
  EXPECT_THAT(index.error().message, HasSubstr("index.ply: face 5 refers to vertex 9999"));

  auto nan = testing::icosphere(1);
  nan.vertices[3].y = std::nan("");
  auto result = readMeshFile(write("nan.ply", testing::binaryPly(nan)));
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error().message, HasSubstr("nan.ply: vertex 3"));
  EXPECT_THAT(result.error().message, HasSubstr("expected finite coordinates"));
}

}  // namespace
}  // namespace fovea::assets
