#pragma once
// A history resource (as Granite's history inputs): textures whose content
// a frame leaves for the next one, such as temporal accumulation's. The
// caller owns one History per view and hands it to each frame's graph:
//
//   graph::History history("ao history", {{"ao history", rgba32fSameAsOutput}});
//   // every frame:
//   graph::HistoryHandle h = graph.importHistory(history);
//   ... b.readHistory(h, 0)           // last frame's content
//   ... b.writeHistory(h, onAdvance)  // this frame's, one handle per layer
//
// Two slots of textures take turns: a frame reads the one the last frame
// wrote and writes the other. The graph, not a pass, advances the history
// (swaps the slots, counts the frame, runs the writer's onAdvance) at the end
// of execute(), and only when the pass that writes it ran: a history is culled
// with its readers, and a frame that culls its writer leaves it as it was.
// The textures are made at execute() (setup makes no GL call), at the sizes
// the layers resolve to against the graph's output size; a new size drops the
// content (valid() turns false as soon as a graph of another size imports it).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/texture_desc.hpp"

namespace fovea::graph {

struct HistoryLayer {
  std::string name;
  TextureDesc desc;
};

class History {
 public:
  History(std::string name, std::vector<HistoryLayer> layers);

  const std::string& name() const { return name_; }
  const std::vector<HistoryLayer>& layers() const { return layers_; }
  // A frame's content is there to read: a pass wrote it, and since then no
  // reset() and no graph of another size.
  bool valid() const { return valid_; }
  // Frames the graph advanced the history by since it was made.
  std::uint32_t frameIndex() const { return frameIndex_; }
  // A camera cut: the next frame finds no content (its textures stay).
  void reset() { valid_ = false; }
  // The first layer's size in the last graph that imported it (0 x 0 before).
  glm::ivec2 size() const;

 private:
  friend class RenderGraph;
  // What importHistory does: the layers' sizes for this graph; another size
  // than the textures' drops the content.
  void resolveFor(glm::ivec2 outputSize);
  // What execute() does first: textures for the resolved sizes.
  core::Result<void> makeTextures();
  const gpu::Texture2D& texture(bool previous, std::size_t layer) const;
  // At the end of a frame whose writer ran: the written slot becomes last frame's.
  void advance();

  std::string name_;
  std::vector<HistoryLayer> layers_;
  std::vector<ResolvedTextureDesc> wanted_;  // resolved in the last importing graph
  std::vector<ResolvedTextureDesc> made_;    // what the textures were made as
  std::array<std::vector<gpu::Texture2D>, 2> slots_;
  int previous_ = 0;  // the slot last frame wrote
  bool valid_ = false;
  std::uint32_t frameIndex_ = 0;
};

}  // namespace fovea::graph
