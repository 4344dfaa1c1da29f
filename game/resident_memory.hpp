#pragma once
// This process's resident set size (what the soak run watches grow): the
// second field of /proc/self/statm, in pages, times the page size. Linux
// only; an unreadable or malformed file is an error naming it.
#include <cstdint>

#include "engine/core/result.hpp"

namespace fovea::game {

core::Result<std::uint64_t> residentBytes();

}  // namespace fovea::game
