#include "engine/graph/history.hpp"

#include <cassert>

namespace fovea::graph {

History::History(std::string name, std::vector<HistoryLayer> layers)
    : name_(std::move(name)), layers_(std::move(layers)) {
  assert(!layers_.empty() && "a history keeps at least one texture");
}

glm::ivec2 History::size() const {
  if (wanted_.empty()) return {0, 0};
  return {wanted_[0].width, wanted_[0].height};
}

void History::resolveFor(glm::ivec2 outputSize) {
  wanted_.clear();
  for (const HistoryLayer& layer : layers_) wanted_.push_back(layer.desc.resolve(outputSize));
  // The content was made at another size: nothing of it can be read.
  if (wanted_ != made_) valid_ = false;
}

core::Result<void> History::makeTextures() {
  if (wanted_ == made_ && !slots_[0].empty()) return {};
  valid_ = false;
  made_.clear();
  for (int s = 0; s < 2; ++s) {
    std::vector<gpu::Texture2D>& slot = slots_[static_cast<std::size_t>(s)];
    slot.clear();
    for (std::size_t l = 0; l < layers_.size(); ++l) {
      const ResolvedTextureDesc& desc = wanted_[l];
      auto texture = gpu::Texture2D::create(core::concat(layers_[l].name, " ", s),
                                            {desc.width, desc.height, desc.format});
      if (!texture) return core::prefixed(texture.error(), core::concat("history '", name_, "': "));
      slot.push_back(std::move(*texture));
    }
  }
  made_ = wanted_;
  return {};
}

const gpu::Texture2D& History::texture(bool previous, std::size_t layer) const {
  const int slot = previous ? previous_ : 1 - previous_;
  return slots_[static_cast<std::size_t>(slot)][layer];
}

void History::advance() {
  previous_ = 1 - previous_;
  valid_ = true;
  ++frameIndex_;
}

}  // namespace fovea::graph
