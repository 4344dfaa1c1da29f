#pragma once
// The name of an entity as given by the file it came from (glTF node name),
// so that the game and the tests can find "altar" or "candle 3".
#include <string>

namespace fovea::scene {

struct NodeName {
  std::string value;
};

}  // namespace fovea::scene
