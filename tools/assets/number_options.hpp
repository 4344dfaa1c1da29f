#pragma once
// Parsing the numeric options of the asset commands (--target-triangles,
// --scale, --seed, --detail) strictly: the whole text must be the number.
#include <cstdint>
#include <string>

#include "engine/core/result.hpp"

namespace fovea::assets {

// `what` names the option in the error, e.g. "--scale".
core::Result<std::uint64_t> parseCount(const std::string& text, const std::string& what);
core::Result<double> parsePositive(const std::string& text, const std::string& what);

}  // namespace fovea::assets
