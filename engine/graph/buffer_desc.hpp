#pragma once
// What a graph buffer is: its size in bytes. Buffers carry light lists, tile
// lists and indirect arguments between passes; a buffer's layout is the
// business of the passes that write and read it (their std430 blocks), so
// the graph knows only the size, which is also what pools and aliases them.
#include <cstddef>
#include <string>

namespace fovea::graph {

struct BufferDesc {
  std::size_t sizeBytes = 0;
  bool operator==(const BufferDesc&) const = default;
  std::string describe() const { return std::to_string(sizeBytes) + " bytes"; }
};

// What a pass needs of a buffer it reads; compile() fails, naming the pass
// and the buffer, when the buffer is smaller.
struct BufferNeeds {
  std::size_t minSizeBytes = 0;
};

}  // namespace fovea::graph
