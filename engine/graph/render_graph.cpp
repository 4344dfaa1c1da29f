#include "engine/graph/render_graph.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <limits>
#include <span>
#include <string_view>

#include "engine/gpu/buffer.hpp"
#include "engine/gpu/debug.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/gpu/texture.hpp"
#include "engine/graph/executor.hpp"
#include "engine/graph/history.hpp"

namespace fovea::graph {
namespace {

// Graph ids start at 1 so that a default-constructed handle is invalid.
std::atomic<std::uint32_t> nextGraphId{1};

}  // namespace

RenderGraph::RenderGraph(glm::ivec2 outputSize) : id_(nextGraphId++), outputSize_(outputSize) {}
RenderGraph::~RenderGraph() = default;

// ---- setup ------------------------------------------------------------------

std::uint32_t RenderGraph::beginPass(const std::string& name, PassKind kind,
                                     std::unique_ptr<PassCallback> callback) {
  compiledOk_ = false;
  Pass pass;
  pass.name = name;
  pass.kind = kind;
  pass.callback = std::move(callback);
  passes_.push_back(std::move(pass));
  return static_cast<std::uint32_t>(passes_.size() - 1);
}

std::string RenderGraph::versionName(std::uint32_t resource, std::uint32_t version) const {
  return core::concat("'", resources_[resource].name, "' v", version);
}

bool RenderGraph::checkHandle(std::uint32_t pass, Texture texture, const char* action,
                              const char* kind) {
  const std::string& passName = passes_[pass].name;
  if (!texture.valid()) {
    setupErrors_.push_back(
        core::concat("pass '", passName, "' ", action, "s an empty ", kind, " handle"));
    return false;
  }
  if (texture.graph_ != id_ || texture.resource_ >= resources_.size()) {
    setupErrors_.push_back(core::concat("pass '", passName, "' ", action, "s a ", kind,
                                        " handle from another render graph (graph ", texture.graph_,
                                        ", this is graph ", id_, ")"));
    return false;
  }
  // The handle types keep the kinds apart; a mismatch is a graph bug.
  assert(resources_[texture.resource_].isBuffer == (std::string_view(kind) == "buffer"));
  return true;
}

std::uint32_t RenderGraph::addResource(Resource resource) {
  resources_.push_back(std::move(resource));
  return static_cast<std::uint32_t>(resources_.size() - 1);
}

Texture PassBuilder::create(const std::string& name, const TextureDesc& desc) {
  RenderGraph::Resource resource;
  resource.name = name;
  resource.desc = desc;
  resource.creator = static_cast<int>(pass_);
  const std::uint32_t index = graph_.addResource(std::move(resource));
  graph_.passes_[pass_].creates.push_back(index);
  return Texture(graph_.id_, index, 0);
}

Buffer PassBuilder::create(const std::string& name, const BufferDesc& desc) {
  RenderGraph::Resource resource;
  resource.name = name;
  resource.isBuffer = true;
  resource.bufferDesc = desc;
  resource.creator = static_cast<int>(pass_);
  const std::uint32_t index = graph_.addResource(std::move(resource));
  graph_.passes_[pass_].creates.push_back(index);
  return Buffer(graph_.id_, index, 0);
}

Texture PassBuilder::read(Texture texture, const TextureNeeds& needs) {
  if (!readResource(texture, "texture").valid()) return texture;
  if (needs.format || needs.outputSize) graph_.passes_[pass_].needs.push_back({texture, needs});
  return texture;
}

Buffer PassBuilder::read(Buffer buffer, const BufferNeeds& needs) {
  const Texture ref(buffer.graph_, buffer.resource_, buffer.version_);
  if (!readResource(ref, "buffer").valid()) return buffer;
  if (needs.minSizeBytes > 0) graph_.passes_[pass_].bufferNeeds.push_back({ref, needs});
  return buffer;
}

Texture PassBuilder::write(Texture texture) { return writeResource(texture, "texture"); }

Buffer PassBuilder::write(Buffer buffer) {
  const Texture written =
      writeResource(Texture(buffer.graph_, buffer.resource_, buffer.version_), "buffer");
  return Buffer(written.graph_, written.resource_, written.version_);
}

// Returns an invalid handle when the read was refused (the error is recorded).
Texture PassBuilder::readResource(Texture texture, const char* kind) {
  if (!graph_.checkHandle(pass_, texture, "read", kind)) return {};
  const auto& resource = graph_.resources_[texture.resource_];
  const auto latest = static_cast<std::uint32_t>(resource.versions.size() - 1);
  if (resource.versions[texture.version_].writer == static_cast<int>(pass_)) {
    graph_.setupErrors_.push_back(
        core::concat("pass '", graph_.passes_[pass_].name, "' reads ",
                     graph_.versionName(texture.resource_, texture.version_),
                     ", which it writes itself: a pass cannot read its own output"));
    return {};
  }
  if (texture.version_ < latest) {
    // Passes run in an order that respects their dependencies; a read of an
    // overwritten version would see the newer content.
    const auto& overwriter = graph_.passes_[static_cast<size_t>(resource.versions[latest].writer)];
    graph_.setupErrors_.push_back(core::concat(
        "pass '", graph_.passes_[pass_].name, "' reads ",
        graph_.versionName(texture.resource_, texture.version_), " but pass '", overwriter.name,
        "' has already written ", graph_.versionName(texture.resource_, latest)));
    return {};
  }
  graph_.resources_[texture.resource_].versions[texture.version_].readers.push_back(pass_);
  graph_.passes_[pass_].reads.push_back(texture);
  return texture;
}

Texture PassBuilder::writeResource(Texture texture, const char* kind) {
  if (!graph_.checkHandle(pass_, texture, "write", kind)) return texture;
  auto& resource = graph_.resources_[texture.resource_];
  if (resource.history >= 0) {
    graph_.setupErrors_.push_back(core::concat(
        "pass '", graph_.passes_[pass_].name, "' writes '", resource.name, "' of history '",
        graph_.histories_[static_cast<size_t>(resource.history)].history->name(),
        "' with write(); a history is written through writeHistory(), which gives this "
        "frame's textures"));
    return texture;
  }
  const auto latest = static_cast<std::uint32_t>(resource.versions.size() - 1);
  if (texture.version_ != latest) {
    const auto& other =
        graph_.passes_[static_cast<size_t>(resource.versions[texture.version_ + 1].writer)];
    graph_.setupErrors_.push_back(
        core::concat("passes '", other.name, "' and '", graph_.passes_[pass_].name, "' both write ",
                     graph_.versionName(texture.resource_, texture.version_ + 1),
                     " (each write must use the latest version's handle)"));
    return texture;
  }
  RenderGraph::Version version;
  version.writer = static_cast<int>(pass_);
  resource.versions.push_back(version);
  Texture written(graph_.id_, texture.resource_, latest + 1);
  graph_.passes_[pass_].writes.push_back(written);
  return written;
}

bool RenderGraph::checkHistory(std::uint32_t pass, HistoryHandle history, const char* action) {
  if (history.graph_ == id_ && history.index_ < histories_.size()) return true;
  setupErrors_.push_back(core::concat(
      "pass '", passes_[pass].name, "' ", action, "s ",
      history.valid() ? "a history handle from another render graph" : "an empty history handle",
      "; expected one from this graph's importHistory()"));
  return false;
}

Texture PassBuilder::readHistory(HistoryHandle history, std::size_t layer,
                                 const TextureNeeds& needs) {
  if (!graph_.checkHistory(pass_, history, "read")) return {};
  const RenderGraph::HistoryUse& use = graph_.histories_[history.index_];
  if (layer >= use.previous.size()) {
    graph_.setupErrors_.push_back(
        core::concat("pass '", graph_.passes_[pass_].name, "' reads layer ", layer, " of history '",
                     use.history->name(), "', which has ", use.previous.size(), " layers"));
    return {};
  }
  return read(Texture(graph_.id_, use.previous[layer], 0), needs);
}

std::vector<Texture> PassBuilder::writeHistory(HistoryHandle history,
                                               std::function<void()> onAdvance) {
  if (!graph_.checkHistory(pass_, history, "write")) return {};
  RenderGraph::HistoryUse& use = graph_.histories_[history.index_];
  if (use.writer >= 0) {
    graph_.setupErrors_.push_back(
        core::concat("passes '", graph_.passes_[static_cast<size_t>(use.writer)].name, "' and '",
                     graph_.passes_[pass_].name, "' both write history '", use.history->name(),
                     "'; one pass writes a history each frame"));
    return {};
  }
  use.writer = static_cast<int>(pass_);
  use.onAdvance = std::move(onAdvance);
  std::vector<Texture> written;
  for (std::uint32_t r : use.next) {
    RenderGraph::Version version;
    version.writer = static_cast<int>(pass_);
    graph_.resources_[r].versions.push_back(version);
    written.push_back(Texture(graph_.id_, r, 1));
    graph_.passes_[pass_].writes.push_back(written.back());
  }
  return written;
}

void PassBuilder::sideEffect() { graph_.passes_[pass_].sideEffect = true; }
void PassBuilder::keep() { graph_.passes_[pass_].keep = true; }

BufferDesc PassBuilder::describe(Buffer buffer) const {
  if (!buffer.valid() || buffer.graph_ != graph_.id_ ||
      buffer.resource_ >= graph_.resources_.size())
    return {};
  return graph_.resources_[buffer.resource_].bufferDesc;
}

ResolvedTextureDesc PassBuilder::describe(Texture texture) const {
  if (!texture.valid() || texture.graph_ != graph_.id_ ||
      texture.resource_ >= graph_.resources_.size())
    return {};
  return graph_.resources_[texture.resource_].desc.resolve(graph_.outputSize_);
}

glm::ivec2 PassBuilder::outputSize() const { return graph_.outputSize_; }

Texture RenderGraph::importTexture(const std::string& name, const gpu::Texture2D& texture) {
  compiledOk_ = false;
  Resource resource;
  resource.name = name;
  resource.imported = true;
  resource.externalTexture = &texture;
  resource.desc = TextureDesc::absolute(texture.format(), texture.width(), texture.height());
  resources_.push_back(std::move(resource));
  return Texture(id_, static_cast<std::uint32_t>(resources_.size() - 1), 0);
}

Texture RenderGraph::importFramebuffer(const std::string& name,
                                       const gpu::Framebuffer& framebuffer) {
  compiledOk_ = false;
  Resource resource;
  resource.name = name;
  resource.imported = true;
  resource.externalFramebuffer = &framebuffer;
  resource.desc =
      TextureDesc::absolute(gpu::TextureFormat::rgba8, framebuffer.width(), framebuffer.height());
  resources_.push_back(std::move(resource));
  return Texture(id_, static_cast<std::uint32_t>(resources_.size() - 1), 0);
}

Buffer RenderGraph::importBuffer(const std::string& name, const gpu::Buffer& buffer) {
  compiledOk_ = false;
  Resource resource;
  resource.name = name;
  resource.imported = true;
  resource.isBuffer = true;
  resource.externalBuffer = &buffer;
  resource.bufferDesc = {buffer.sizeBytes()};
  return Buffer(id_, addResource(std::move(resource)), 0);
}

Buffer RenderGraph::uploadBuffer(const std::string& name, std::vector<std::byte> content) {
  compiledOk_ = false;
  Resource resource;
  resource.name = name;
  resource.isBuffer = true;
  resource.uploaded = true;
  resource.bufferDesc = {content.size()};
  resource.content = std::move(content);
  return Buffer(id_, addResource(std::move(resource)), 0);
}

void RenderGraph::markOutput(Buffer buffer) {
  compiledOk_ = false;
  if (!buffer.valid() || buffer.graph_ != id_ || buffer.resource_ >= resources_.size()) {
    setupErrors_.push_back(
        "markOutput: the buffer handle is empty or belongs to another render graph");
    return;
  }
  resources_[buffer.resource_].outputVersions.push_back(buffer.version_);
}

HistoryHandle RenderGraph::importHistory(History& history) {
  compiledOk_ = false;
  for (std::uint32_t h = 0; h < histories_.size(); ++h)
    if (histories_[h].history == &history) return HistoryHandle(id_, h);
  history.resolveFor(outputSize_);
  HistoryUse use;
  use.history = &history;
  const auto index = static_cast<int>(histories_.size());
  for (bool previous : {true, false})
    for (std::size_t l = 0; l < history.layers().size(); ++l) {
      Resource resource;
      resource.name = history.layers()[l].name + (previous ? " (last frame)" : "");
      resource.desc = history.layers()[l].desc;
      resource.history = index;
      resource.layer = l;
      resource.historyPrevious = previous;
      resources_.push_back(std::move(resource));
      (previous ? use.previous : use.next)
          .push_back(static_cast<std::uint32_t>(resources_.size() - 1));
    }
  histories_.push_back(std::move(use));
  return HistoryHandle(id_, static_cast<std::uint32_t>(index));
}

void RenderGraph::markOutput(Texture texture) {
  compiledOk_ = false;
  if (!texture.valid() || texture.graph_ != id_ || texture.resource_ >= resources_.size()) {
    setupErrors_.push_back("markOutput: the handle is empty or belongs to another render graph");
    return;
  }
  if (resources_[texture.resource_].history >= 0) {
    // Its content lives on in the history; an output would have to outlive
    // the swap at the frame's end.
    setupErrors_.push_back(core::concat("markOutput: '", resources_[texture.resource_].name,
                                        "' is a history's texture, which cannot be an output; "
                                        "expected a texture a pass writes"));
    return;
  }
  resources_[texture.resource_].outputVersions.push_back(texture.version_);
}

std::string RenderGraph::resourceName(Buffer buffer) const {
  return resourceName(Texture(buffer.graph_, buffer.resource_, buffer.version_));
}

std::string RenderGraph::resourceName(Texture texture) const {
  if (texture.graph_ != id_ || texture.resource_ >= resources_.size()) return "(foreign handle)";
  return resources_[texture.resource_].name;
}

bool RenderGraph::isOutputVersion(const Resource& resource, std::uint32_t version) const {
  if (resource.history >= 0) return false;  // kept for the next frame, not read after this one
  if (resource.imported) return version > 0;
  return std::find(resource.outputVersions.begin(), resource.outputVersions.end(), version) !=
         resource.outputVersions.end();
}

// ---- compile ----------------------------------------------------------------

core::Result<void> RenderGraph::validate(const GraphLimits& limits) const {
  std::vector<std::string> errors = setupErrors_;
  for (std::uint32_t r = 0; r < resources_.size(); ++r) {
    const Resource& resource = resources_[r];
    // Version 0 of a transient has no content: only a write gives it some
    // (or the graph's upload). A history's textures are checked once per
    // history, below.
    if (!resource.imported && !resource.uploaded && resource.history < 0)
      for (std::uint32_t reader : resource.versions[0].readers)
        errors.push_back(core::concat("pass '", passes_[reader].name, "' reads ", versionName(r, 0),
                                      " but no pass writes it before"));
    if (resource.isBuffer && !resource.imported && resource.bufferDesc.sizeBytes == 0) {
      const std::string by =
          resource.creator >= 0
              ? core::concat("created by pass '",
                             passes_[static_cast<size_t>(resource.creator)].name, "'")
              : std::string("uploaded");
      errors.push_back(core::concat("buffer '", resource.name, "' (", by,
                                    ") has size 0 bytes; expected at least 1"));
    }
    if (!resource.imported && !resource.isBuffer && resource.history < 0) {
      const auto size = resource.desc.resolve(outputSize_);
      const std::string creator =
          resource.creator >= 0 ? passes_[static_cast<size_t>(resource.creator)].name : "?";
      if (size.width <= 0 || size.height <= 0)
        errors.push_back(core::concat("texture '", resource.name, "' (created by pass '", creator,
                                      "') has size ", size.width, "x", size.height,
                                      "; expected at least 1x1"));
      else if (size.width > limits.maxTextureSize || size.height > limits.maxTextureSize)
        errors.push_back(core::concat("texture '", resource.name, "' (created by pass '", creator,
                                      "') has size ", size.width, "x", size.height,
                                      ", above GL_MAX_TEXTURE_SIZE ", limits.maxTextureSize));
    }
    for (std::uint32_t version : resource.outputVersions)
      if (version >= resource.versions.size() ||
          (version == 0 && !resource.imported && !resource.uploaded))
        errors.push_back(
            core::concat("markOutput: ", versionName(r, version), " is never written by any pass"));
  }
  validateHistories(limits, errors);
  checkNeeds(errors);
  if (errors.empty()) return {};
  std::string message =
      core::concat("render graph: ", errors.size(), " error", errors.size() == 1 ? "" : "s", ":");
  for (const auto& error : errors) message += "\n  " + error;
  return core::fail(message);
}

void RenderGraph::validateHistories(const GraphLimits& limits,
                                    std::vector<std::string>& errors) const {
  for (const HistoryUse& use : histories_)
    for (const HistoryLayer& layer : use.history->layers()) {
      const auto size = layer.desc.resolve(outputSize_);
      if (size.width <= 0 || size.height <= 0 || size.width > limits.maxTextureSize ||
          size.height > limits.maxTextureSize)
        errors.push_back(core::concat("history '", use.history->name(), "' layer '", layer.name,
                                      "' has size ", size.width, "x", size.height,
                                      "; expected 1x1 to ", limits.maxTextureSize, "x",
                                      limits.maxTextureSize));
    }
}

void RenderGraph::checkNeeds(std::vector<std::string>& errors) const {
  for (const Pass& pass : passes_)
    for (const BufferNeed& need : pass.bufferNeeds) {
      const Resource& resource = resources_[need.buffer.resource_];
      if (resource.bufferDesc.sizeBytes >= need.needs.minSizeBytes) continue;
      errors.push_back(core::concat("pass '", pass.name, "' needs buffer '", resource.name,
                                    "' of at least ", need.needs.minSizeBytes, " bytes; it is ",
                                    resource.bufferDesc.describe()));
    }
  for (const Pass& pass : passes_)
    for (const Need& need : pass.needs) {
      const Resource& resource = resources_[need.texture.resource_];
      const ResolvedTextureDesc actual = resource.desc.resolve(outputSize_);
      ResolvedTextureDesc wanted = actual;
      if (need.needs.format) wanted.format = *need.needs.format;
      if (need.needs.outputSize) {
        wanted.width = outputSize_.x;
        wanted.height = outputSize_.y;
      }
      if (wanted == actual) continue;
      errors.push_back(core::concat("pass '", pass.name, "' needs '", resource.name, "' as ",
                                    wanted.describe(),
                                    need.needs.outputSize ? " (the graph's output size)" : "",
                                    "; it is ", actual.describe()));
    }
}

void RenderGraph::cull(std::vector<bool>& live) {
  // A history's writes are not outputs, so its writer lives only for what
  // the frame needs of it. But while another live pass reads last frame's
  // content, the history is in use and its writer must advance it: that
  // writer becomes a root and the counts start again (roots only grow, so
  // this ends, after at most one round per history). Reading last frame's
  // content is not a dependency on this frame's writer, which is why the
  // temporal pass, which reads and writes its history, can still be culled.
  std::vector<bool> roots(passes_.size(), false);
  for (bool revived = true; revived;) {
    cullFrom(roots, live);
    revived = false;
    for (const HistoryUse& use : histories_) {
      if (use.writer < 0 || live[static_cast<size_t>(use.writer)]) continue;
      for (std::uint32_t r : use.previous)
        for (std::uint32_t reader : resources_[r].versions[0].readers)
          if (static_cast<int>(reader) != use.writer && live[reader])
            revived = roots[static_cast<size_t>(use.writer)] = true;
    }
  }
  for (std::uint32_t p = 0; p < passes_.size(); ++p)
    if (!live[p]) compiled_.culled.push_back({p, passes_[p].name, cullReason(p)});
}

void RenderGraph::cullFrom(const std::vector<bool>& roots, std::vector<bool>& live) {
  // Reference counting as in Filament / skaarj1989's FrameGraph: a version is
  // needed while a live pass reads it or it is an output; a pass is needed
  // while one of its written versions is, or it has a side effect.
  const size_t count = passes_.size();
  std::vector<std::vector<int>> versionRefs(resources_.size());
  for (std::uint32_t r = 0; r < resources_.size(); ++r) {
    const Resource& resource = resources_[r];
    versionRefs[r].resize(resource.versions.size());
    for (std::uint32_t v = 0; v < resource.versions.size(); ++v)
      versionRefs[r][v] = static_cast<int>(resource.versions[v].readers.size()) +
                          (isOutputVersion(resource, v) ? 1 : 0);
  }
  std::vector<int> passRefs(count, 0);
  std::vector<std::uint32_t> unneeded;
  for (std::uint32_t p = 0; p < count; ++p) {
    const Pass& pass = passes_[p];
    passRefs[p] = (pass.sideEffect || pass.keep || roots[p]) ? 1 : 0;
    for (const Texture& w : pass.writes) passRefs[p] += versionRefs[w.resource_][w.version_] > 0;
    if (passRefs[p] == 0) unneeded.push_back(p);
  }
  live.assign(count, true);
  while (!unneeded.empty()) {
    const std::uint32_t p = unneeded.back();
    unneeded.pop_back();
    live[p] = false;
    for (const Texture& read : passes_[p].reads) {
      if (--versionRefs[read.resource_][read.version_] > 0) continue;
      const int writer = resources_[read.resource_].versions[read.version_].writer;
      if (writer >= 0 && live[static_cast<size_t>(writer)] &&
          --passRefs[static_cast<size_t>(writer)] == 0)
        unneeded.push_back(static_cast<std::uint32_t>(writer));
    }
  }
}

std::string RenderGraph::cullReason(std::uint32_t p) const {
  std::string reason;
  std::vector<int> historiesSaid;
  for (const Texture& w : passes_[p].writes) {
    const Resource& resource = resources_[w.resource_];
    const auto& readers = resource.versions[w.version_].readers;
    std::string why;
    if (resource.history >= 0 && readers.empty()) {
      // Once per history, not per layer.
      if (std::find(historiesSaid.begin(), historiesSaid.end(), resource.history) !=
          historiesSaid.end())
        continue;
      historiesSaid.push_back(resource.history);
      why = core::concat("history '",
                         histories_[static_cast<size_t>(resource.history)].history->name(),
                         "' is read by no other live pass (a history is not an output)");
    } else {
      why = versionName(w.resource_, w.version_);
      if (readers.empty()) {
        why += " is read by no pass and is not an output";
      } else {
        why += " is read only by culled pass";
        for (std::uint32_t reader : readers) why += " '" + passes_[reader].name + "'";
      }
    }
    reason += (reason.empty() ? "" : "; ") + why;
  }
  if (reason.empty()) reason = "writes nothing and has no side effect";
  return reason;
}

namespace {

// Greedy interval assignment in order of first use: a slot of the same
// descriptor is reused once its previous occupant's last use is over. The
// same rule for textures and buffers.
template <class Transient, class Desc>
void assignSlots(std::vector<Transient>& transients, std::vector<Desc>& slots) {
  std::vector<int> slotBusyUntil;
  std::vector<size_t> byFirstUse(transients.size());
  for (size_t i = 0; i < byFirstUse.size(); ++i) byFirstUse[i] = i;
  std::stable_sort(byFirstUse.begin(), byFirstUse.end(), [&](size_t a, size_t b) {
    return transients[a].firstUse < transients[b].firstUse;
  });
  for (size_t i : byFirstUse) {
    Transient& transient = transients[i];
    for (size_t s = 0; s < slots.size(); ++s) {
      if (slots[s] == transient.desc && slotBusyUntil[s] < transient.firstUse) {
        transient.slot = static_cast<int>(s);
        break;
      }
    }
    if (transient.slot < 0) {
      slots.push_back(transient.desc);
      slotBusyUntil.push_back(-1);
      transient.slot = static_cast<int>(slots.size() - 1);
    }
    slotBusyUntil[static_cast<size_t>(transient.slot)] = transient.lastUse;
  }
}

}  // namespace

void RenderGraph::assignTextures(const std::vector<bool>& live) {
  const int end = static_cast<int>(compiled_.order.size());
  std::vector<int> first(resources_.size(), std::numeric_limits<int>::max());
  std::vector<int> last(resources_.size(), -1);
  for (int position = 0; position < end; ++position) {
    const Pass& pass = passes_[compiled_.order[static_cast<size_t>(position)]];
    auto touch = [&](std::uint32_t r) {
      first[r] = std::min(first[r], position);
      last[r] = std::max(last[r], position);
    };
    for (std::uint32_t r : pass.creates) touch(r);
    for (const Texture& t : pass.reads) touch(t.resource_);
    for (const Texture& t : pass.writes) touch(t.resource_);
  }
  (void)live;
  slotOfResource_.assign(resources_.size(), -1);
  auto transient = [&](std::uint32_t r) {
    const Resource& resource = resources_[r];
    return !resource.imported && resource.history < 0 && last[r] >= 0;
  };
  for (std::uint32_t r = 0; r < resources_.size(); ++r) {
    const Resource& resource = resources_[r];
    if (!transient(r)) continue;
    // Outputs are read after the frame, so their resource is never reused in it.
    const int lastUse = resource.outputVersions.empty() ? last[r] : end;
    if (resource.isBuffer)
      // An uploaded buffer is filled before the first pass, so it is busy from then.
      compiled_.bufferTransients.push_back({.name = resource.name,
                                            .desc = resource.bufferDesc,
                                            .firstUse = resource.uploaded ? 0 : first[r],
                                            .lastUse = lastUse});
    else
      compiled_.transients.push_back({.name = resource.name,
                                      .desc = resource.desc.resolve(outputSize_),
                                      .firstUse = first[r],
                                      .lastUse = lastUse});
  }
  assignSlots(compiled_.transients, compiled_.slots);
  assignSlots(compiled_.bufferTransients, compiled_.bufferSlots);
  size_t nextTexture = 0, nextBuffer = 0;
  for (std::uint32_t r = 0; r < resources_.size(); ++r)
    if (transient(r))
      slotOfResource_[r] = resources_[r].isBuffer ? compiled_.bufferTransients[nextBuffer++].slot
                                                  : compiled_.transients[nextTexture++].slot;
}

core::Result<void> RenderGraph::compile(const GraphLimits& limits) {
  compiledOk_ = false;
  compiled_ = {};
  if (auto valid = validate(limits); !valid) return valid;
  std::vector<bool> live;
  cull(live);
  // Declaration order respects every dependency (see the header).
  for (std::uint32_t p = 0; p < passes_.size(); ++p)
    if (live[p]) compiled_.order.push_back(p);
  assignTextures(live);
  compiledOk_ = true;
  return {};
}

// ---- execute ----------------------------------------------------------------

const gpu::Buffer* RenderGraph::physicalBuffer(std::uint32_t resource) const {
  const Resource& r = resources_[resource];
  if (r.imported) return r.externalBuffer;
  const int slot = slotOfResource_[resource];
  if (slot < 0 || static_cast<size_t>(slot) >= slotBuffers_.size()) return nullptr;
  return slotBuffers_[static_cast<size_t>(slot)];
}

const gpu::Texture2D* RenderGraph::physicalTexture(std::uint32_t resource) const {
  const Resource& r = resources_[resource];
  assert(!r.isBuffer);
  if (r.imported) return r.externalTexture;
  if (r.history >= 0)
    return &histories_[static_cast<size_t>(r.history)].history->texture(r.historyPrevious, r.layer);
  const int slot = slotOfResource_[resource];
  if (slot < 0 || static_cast<size_t>(slot) >= slotTextures_.size()) return nullptr;
  return slotTextures_[static_cast<size_t>(slot)];
}

core::Result<void> RenderGraph::execute(Executor& executor) {
  if (!compiledOk_) return core::fail("render graph: execute() before a successful compile()");
  executor.beginFrame();
  slotTextures_.clear();
  for (size_t s = 0; s < compiled_.slots.size(); ++s) {
    std::string label = "graph:";
    for (const auto& transient : compiled_.transients)
      if (transient.slot == static_cast<int>(s)) label += " " + transient.name;
    auto texture = executor.pool().acquire(compiled_.slots[s], label);
    if (!texture) return std::unexpected(texture.error());
    slotTextures_.push_back(*texture);
  }
  slotBuffers_.clear();
  for (size_t s = 0; s < compiled_.bufferSlots.size(); ++s) {
    std::string label = "graph:";
    for (const auto& transient : compiled_.bufferTransients)
      if (transient.slot == static_cast<int>(s)) label += " " + transient.name;
    slotBuffers_.push_back(executor.bufferPool().acquire(compiled_.bufferSlots[s], label));
  }
  // Uploads: each live uploaded buffer gets its content before the first pass.
  for (std::uint32_t r = 0; r < resources_.size(); ++r)
    if (resources_[r].uploaded && slotOfResource_[r] >= 0)
      slotBuffers_[static_cast<size_t>(slotOfResource_[r])]->update(
          0, std::span<const std::byte>(resources_[r].content));
  // A history whose passes were all culled needs no textures this frame.
  std::vector<bool> live(passes_.size(), false);
  for (std::uint32_t p : compiled_.order) live[p] = true;
  for (HistoryUse& use : histories_) {
    bool used = use.writer >= 0 && live[static_cast<size_t>(use.writer)];
    for (std::uint32_t r : use.previous)
      for (std::uint32_t reader : resources_[r].versions[0].readers) used = used || live[reader];
    if (!used) continue;
    if (auto made = use.history->makeTextures(); !made) return made;
  }
  gpu::PassTimer& timer = executor.timer();
  timer.beginFrame();
  {
    gpu::DebugGroup frameGroup("frame");
    for (std::uint32_t p : compiled_.order) {
      gpu::DebugGroup group(passes_[p].name);
      timer.beginPass(passes_[p].name, passKindTag(passes_[p].kind));
      PassResources resources(*this, executor, p);
      passes_[p].callback->execute(resources);
      timer.endPass();
    }
  }
  timer.endFrame();
  // The frame is over: each history whose writer ran now holds this frame
  // as last frame's (never inside a pass: a later pass of this frame may
  // still read last frame's content).
  for (HistoryUse& use : histories_) {
    if (use.writer < 0 || !live[static_cast<size_t>(use.writer)]) continue;
    use.history->advance();
    if (use.onAdvance) use.onAdvance();
  }
  return {};
}

const gpu::Texture2D& RenderGraph::outputTexture(Texture texture) const {
  assert(texture.graph_ == id_ && texture.resource_ < resources_.size());
  const gpu::Texture2D* physical = physicalTexture(texture.resource_);
  assert(physical &&
         "outputTexture: not an imported texture or a marked output of an executed graph");
  return *physical;
}

const gpu::Buffer& RenderGraph::outputBuffer(Buffer buffer) const {
  assert(buffer.graph_ == id_ && buffer.resource_ < resources_.size());
  const gpu::Buffer* physical = physicalBuffer(buffer.resource_);
  assert(physical &&
         "outputBuffer: not an imported buffer or a marked output of an executed graph");
  return *physical;
}

// ---- pass resources ---------------------------------------------------------

void PassResources::checkDeclared(std::uint32_t resource) const {
  const auto& pass = graph_.passes_[pass_];
  const bool declared = std::any_of(pass.reads.begin(), pass.reads.end(),
                                    [&](const Texture& t) { return t.resource() == resource; }) ||
                        std::any_of(pass.writes.begin(), pass.writes.end(),
                                    [&](const Texture& t) { return t.resource() == resource; });
  (void)declared;
  assert(declared && "a pass used a resource it did not declare in setup");
}

const gpu::Buffer& PassResources::buffer(Buffer handle) const {
  checkDeclared(handle.resource());
  const gpu::Buffer* physical = graph_.physicalBuffer(handle.resource());
  assert(physical && "buffer() of a resource the graph gave no buffer");
  return *physical;
}

const gpu::Texture2D& PassResources::texture(Texture handle) const {
  checkDeclared(handle.resource());
  const gpu::Texture2D* physical = graph_.physicalTexture(handle.resource());
  assert(physical && "texture() of an imported framebuffer; use framebuffer()");
  return *physical;
}

glm::ivec2 PassResources::size(Texture handle) const {
  const auto desc = graph_.resources_[handle.resource()].desc.resolve(graph_.outputSize_);
  return {desc.width, desc.height};
}

glm::ivec2 PassResources::outputSize() const { return graph_.outputSize_; }

void PassResources::drawFullscreenTriangle() const { executor_.fullscreenTriangle().draw(); }

const gpu::Framebuffer& PassResources::framebuffer(const std::vector<Texture>& colors,
                                                   Texture depth) {
  if (colors.size() == 1 && !depth.valid()) {
    checkDeclared(colors[0].resource());
    if (const auto* external = graph_.resources_[colors[0].resource()].externalFramebuffer)
      return *external;
  }
  std::vector<const gpu::Texture2D*> colorTextures;
  for (const Texture& color : colors) colorTextures.push_back(&texture(color));
  return executor_.framebuffer(colorTextures, depth.valid() ? &texture(depth) : nullptr);
}

}  // namespace fovea::graph
