// `fovea bake`'s mesh reader on headers that declare far more than the file
// holds: refused with a message before OpenMesh or zlib allocate, within a
// few hundred MB (bounded_memory.hpp).
#include <zlib.h>

#include "tests/unit/limits/bounded_memory.hpp"
#include "tests/unit/limits/scratch.hpp"
#include "tools/assets/mesh_reader.hpp"

namespace fovea::assets {
namespace {

using limits_test::writeScratch;

std::string readError(const std::filesystem::path& file) {
  auto soup = readMeshFile(file);
  return soup ? std::string() : soup.error().message;
}

std::string plyDeclaring(const std::string& faces) {
  return "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
         "property float z\nelement face " +
         faces +
         "\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
}

std::string gzip(const std::string& text) {
  z_stream stream{};
  deflateInit2(&stream, Z_BEST_COMPRESSION, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY);
  std::string out(deflateBound(&stream, static_cast<uLong>(text.size())) + 32, '\0');
  stream.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(text.data()));
  stream.avail_in = static_cast<uInt>(text.size());
  stream.next_out = reinterpret_cast<Bytef*>(out.data());
  stream.avail_out = static_cast<uInt>(out.size());
  deflate(&stream, Z_FINISH);
  out.resize(stream.total_out);
  deflateEnd(&stream);
  return out;
}

TEST(MeshLimits, PlyDeclaring10To12FacesIsRefused) {
  const auto file = writeScratch("huge.ply", plyDeclaring("1000000000000"));
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT(
      [&] { return readError(file); },
      "header declares 3 vertices and 1000000000000 faces; fovea accepts at most 33554432 of "
      "each");
}

TEST(MeshLimits, GzippedPlyDeclaring10To12FacesIsRefused) {
  const auto file = writeScratch("huge.ply.gz", gzip(plyDeclaring("1000000000000")));
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT([&] { return readError(file); },
                                        "and 1000000000000 faces; fovea accepts at most");
}

// A count beyond 64 bits is refused too, not handed to OpenMesh to misread.
TEST(MeshLimits, PlyCountBeyond64BitsIsRefused) {
  const auto file = writeScratch("overflow.ply", plyDeclaring("99999999999999999999999"));
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT([&] { return readError(file); },
                                        "fovea accepts at most 33554432 of each");
}

// Within fovea's limit but more than 137 bytes can hold.
TEST(MeshLimits, PlyDeclaringMoreFacesThanItsBytesIsRefused) {
  const auto file = writeScratch("overlong.ply", plyDeclaring("30000000"));
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT([&] { return readError(file); },
                                        "faces, more than a file of");
}

// OFF counts go through the same checks (stoull used to throw on this one).
TEST(MeshLimits, OffCountBeyond64BitsIsRefused) {
  const auto file = writeScratch("overflow.off", "OFF\n3 99999999999999999999999 0\n");
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT([&] { return readError(file); },
                                        "fovea accepts at most 33554432 of each");
}

TEST(MeshLimits, FileOverOneGibIsRefusedUnread) {
  const auto file = limits_test::sparseScratch("huge.stl", std::uintmax_t(3) << 30);
  EXPECT_CLEAN_ERROR_UNDER_MEMORY_LIMIT(
      [&] { return readError(file); },
      "3221225472 bytes; fovea reads at most 1073741824 bytes of mesh");
}

}  // namespace
}  // namespace fovea::assets
