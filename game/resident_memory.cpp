#include "game/resident_memory.hpp"

#include <unistd.h>

#include <fstream>

namespace fovea::game {

core::Result<std::uint64_t> residentBytes() {
  constexpr const char* kFile = "/proc/self/statm";
  std::ifstream in(kFile);
  if (!in) return core::fail(kFile, ": cannot be read (resident memory is measured on Linux)");
  std::uint64_t sizePages = 0;
  std::uint64_t residentPages = 0;
  if (!(in >> sizePages >> residentPages))
    return core::fail(kFile, ": expected the size and resident pages as two numbers");
  return residentPages * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

}  // namespace fovea::game
