#pragma once
// A frame's render graph in the style of Filament's FrameGraph:
//
//   struct BlurData { graph::Texture input, output; };
//   auto& blur = graph.addPass<BlurData>("blur",
//       [&](graph::PassBuilder& b, BlurData& d) {
//         d.input = b.read(ao);
//         d.output = b.write(b.create("ao blurred", TextureDesc::sameAsOutput(R8)));
//       },
//       [=](const BlurData& d, graph::PassResources& r) { ... draw into r.framebuffer({d.output})
//       });
//
// An optional kind tag after the name (graph::PassKind, "ao blur") is what
// timings are summed by; the name is for debug groups and dumps.
//
// Setup runs at once and only records: no GL. compile() validates (each
// pass's declared needs against the textures it reads included), culls what
// no output needs and assigns physical textures (transients whose lifetimes
// do not overlap share one). execute() runs the live passes in declaration
// order, each in a debug group with a timer, on textures from the Executor's
// pool. Declaration order is always a valid order: a pass can only read
// versions that earlier passes wrote, and only write a texture's latest
// version, so no pass can depend on a later one.
//
// Buffers (SSBOs, uniform blocks, indirect arguments: light lists, tile
// lists) are resources of their own kind, graph::Buffer, created, read,
// written, validated, culled, pooled and aliased by the same rules as
// textures; the graph knows only their size (buffer_desc.hpp).
//
// State kept across frames is a History (history.hpp): imported once per
// graph, read as last frame's content, written by one pass, advanced by the
// graph after the frame, culled with its readers.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/core/result.hpp"
#include "engine/graph/buffer_desc.hpp"
#include "engine/graph/pass_kind.hpp"
#include "engine/graph/texture_desc.hpp"

namespace fovea::gpu {
class Buffer;
class Framebuffer;
class Texture2D;
}  // namespace fovea::gpu

namespace fovea::graph {

class Executor;
class History;
class RenderGraph;

// A versioned handle to a graph texture: each write makes a new version.
class Texture {
 public:
  Texture() = default;
  bool valid() const { return graph_ != 0; }
  std::uint32_t resource() const { return resource_; }
  std::uint32_t version() const { return version_; }
  bool operator==(const Texture&) const = default;

 private:
  friend class RenderGraph;
  friend class PassBuilder;
  Texture(std::uint32_t graph, std::uint32_t resource, std::uint32_t version)
      : graph_(graph), resource_(resource), version_(version) {}
  std::uint32_t graph_ = 0;
  std::uint32_t resource_ = 0;
  std::uint32_t version_ = 0;
};

// A versioned handle to a graph buffer, as Texture is to a texture. Inside
// the graph both kinds share one list of resources, so a Buffer is a
// Texture's fields under another type: the types keep a pass from binding
// one as the other.
class Buffer {
 public:
  Buffer() = default;
  bool valid() const { return graph_ != 0; }
  std::uint32_t resource() const { return resource_; }
  std::uint32_t version() const { return version_; }
  bool operator==(const Buffer&) const = default;

 private:
  friend class RenderGraph;
  friend class PassBuilder;
  friend class PassResources;
  Buffer(std::uint32_t graph, std::uint32_t resource, std::uint32_t version)
      : graph_(graph), resource_(resource), version_(version) {}
  std::uint32_t graph_ = 0;
  std::uint32_t resource_ = 0;
  std::uint32_t version_ = 0;
};

// A History imported into one graph (RenderGraph::importHistory).
class HistoryHandle {
 public:
  HistoryHandle() = default;
  bool valid() const { return graph_ != 0; }
  bool operator==(const HistoryHandle&) const = default;

 private:
  friend class RenderGraph;
  friend class PassBuilder;
  HistoryHandle(std::uint32_t graph, std::uint32_t index) : graph_(graph), index_(index) {}
  std::uint32_t graph_ = 0;
  std::uint32_t index_ = 0;
};

// What a pass needs of a texture it reads; compile() fails, naming the pass
// and the texture, when the texture is otherwise.
struct TextureNeeds {
  std::optional<gpu::TextureFormat> format = std::nullopt;  // none: any format
  bool outputSize = false;                                  // the graph's output size
};

class PassBuilder {
 public:
  Texture create(const std::string& name, const TextureDesc& desc);
  // A pass may not read a version it writes itself (that is a feedback loop).
  Texture read(Texture texture, const TextureNeeds& needs = {});
  // Returns the new version; later readers must use it.
  Texture write(Texture texture);
  // Buffers, by the same rules as textures.
  Buffer create(const std::string& name, const BufferDesc& desc);
  Buffer read(Buffer buffer, const BufferNeeds& needs = {});
  Buffer write(Buffer buffer);
  // The pass does something outside the graph (a read-back, a file): never culled.
  void sideEffect();
  // Keep the pass even when nothing uses its outputs (debugging, benchmarks).
  void keep();
  // Last frame's content of one layer of a history (read it only where
  // History::valid() said so at setup). Reading it does not keep this frame's
  // writer alive by itself: a pass lives for what this frame needs of it.
  Texture readHistory(HistoryHandle history, std::size_t layer, const TextureNeeds& needs = {});
  // This frame's content of every layer, in layer order; the pass must write
  // them all. One pass per graph writes a history. If the pass runs, the
  // graph advances the history after the frame and then calls onAdvance
  // (what the content depends on, such as the camera, is recorded there, not
  // in execute). Writes to a history are not outputs: its writer is culled
  // unless this frame needs its other outputs or another live pass reads
  // the history's last frame.
  std::vector<Texture> writeHistory(HistoryHandle history, std::function<void()> onAdvance = {});
  // The texture's format and size as declared (imported: as it is); for a
  // pass that adapts to its input. An invalid handle describes as 0 x 0.
  ResolvedTextureDesc describe(Texture texture) const;
  BufferDesc describe(Buffer buffer) const;  // an invalid handle: 0 bytes
  glm::ivec2 outputSize() const;

 private:
  friend class RenderGraph;
  PassBuilder(RenderGraph& graph, std::uint32_t pass) : graph_(graph), pass_(pass) {}
  // The checks and records both kinds share; `kind` names it in errors.
  Texture readResource(Texture ref, const char* kind);
  Texture writeResource(Texture ref, const char* kind);
  RenderGraph& graph_;
  std::uint32_t pass_;
};

// What a pass's execute callback may touch: the textures it declared.
class PassResources {
 public:
  const gpu::Texture2D& texture(Texture handle) const;
  glm::ivec2 size(Texture handle) const;
  const gpu::Buffer& buffer(Buffer handle) const;
  // A framebuffer over the given targets (cached across frames by the Executor).
  // An imported framebuffer (e.g. the window's) is returned as it is.
  const gpu::Framebuffer& framebuffer(const std::vector<Texture>& colors, Texture depth = {});
  glm::ivec2 outputSize() const;
  // Draws the Executor's covering triangle (shaders/fullscreen.vert) into the bound framebuffer.
  void drawFullscreenTriangle() const;

 private:
  friend class RenderGraph;
  PassResources(RenderGraph& graph, Executor& executor, std::uint32_t pass)
      : graph_(graph), executor_(executor), pass_(pass) {}
  void checkDeclared(std::uint32_t resource) const;
  RenderGraph& graph_;
  Executor& executor_;
  std::uint32_t pass_;
};

struct GraphLimits {
  int maxTextureSize = 16384;  // GL_MAX_TEXTURE_SIZE of the context that will execute
};

struct CulledPass {
  std::uint32_t pass = 0;  // declaration index
  std::string name;
  std::string reason;  // which unused resource made it unneeded
};

struct TransientTexture {
  std::string name;
  ResolvedTextureDesc desc;
  int firstUse = 0;  // index into CompiledGraph::order
  int lastUse = 0;   // order.size() when it is a graph output (lives past the frame)
  int slot = -1;     // physical texture; equal slots share one texture
};

struct TransientBuffer {
  std::string name;
  BufferDesc desc;
  int firstUse = 0;  // 0 for an uploaded buffer: the graph fills it before the first pass
  int lastUse = 0;   // order.size() when it is a graph output
  int slot = -1;     // physical buffer; equal slots share one buffer
};

struct CompiledGraph {
  std::vector<std::uint32_t> order;  // live passes in declaration order (their indices)
  std::vector<CulledPass> culled;
  std::vector<TransientTexture> transients;       // live transient textures, by resource index
  std::vector<ResolvedTextureDesc> slots;         // one physical texture each
  std::vector<TransientBuffer> bufferTransients;  // live transient buffers, by resource index
  std::vector<BufferDesc> bufferSlots;            // one physical buffer each
};

class RenderGraph {
 public:
  explicit RenderGraph(glm::ivec2 outputSize);
  ~RenderGraph();
  RenderGraph(const RenderGraph&) = delete;
  RenderGraph& operator=(const RenderGraph&) = delete;

  template <class Data, class Setup, class Execute>
  const Data& addPass(const std::string& name, PassKind kind, Setup&& setup, Execute&& execute);
  template <class Data, class Setup, class Execute>
  const Data& addPass(const std::string& name, Setup&& setup, Execute&& execute) {
    return addPass<Data>(name, PassKind::other, std::forward<Setup>(setup),
                         std::forward<Execute>(execute));
  }

  // External textures: writes to them are the graph's outputs.
  Texture importTexture(const std::string& name, const gpu::Texture2D& texture);
  Texture importFramebuffer(const std::string& name, const gpu::Framebuffer& framebuffer);
  // Keeps a transient alive after execute() so the caller can read it (tests,
  // debug views): the pass that writes this version becomes an output.
  void markOutput(Texture texture);
  // A history for this frame; the same history again gives the same handle
  // (one import per graph, however many passes use it). It must outlive
  // execute(). A graph of another size than the history's textures drops
  // its content here, so History::valid() is right from now on.
  HistoryHandle importHistory(History& history);
  // An external buffer: writes to it are outputs, as to an imported texture.
  Buffer importBuffer(const std::string& name, const gpu::Buffer& buffer);
  // A buffer whose version 0 holds `content` (per-frame data such as the
  // point lights): the graph keeps the bytes and uploads them into a pooled
  // buffer when it executes, so setup makes no GL call. Not an output; a
  // graph in which no live pass reads it uploads nothing.
  Buffer uploadBuffer(const std::string& name, std::vector<std::byte> content);
  void markOutput(Buffer buffer);

  core::Result<void> compile(const GraphLimits& limits = {});
  core::Result<void> execute(Executor& executor);

  // After execute(): the texture behind an imported handle or a marked output,
  // valid until the executor runs its next graph.
  const gpu::Texture2D& outputTexture(Texture texture) const;
  const gpu::Buffer& outputBuffer(Buffer buffer) const;

  const CompiledGraph& compiled() const { return compiled_; }
  bool isCompiled() const { return compiledOk_; }
  glm::ivec2 outputSize() const { return outputSize_; }
  std::string resourceName(Texture texture) const;
  std::string resourceName(Buffer buffer) const;
  std::size_t passCount() const { return passes_.size(); }
  PassKind passKind(std::uint32_t pass) const { return passes_[pass].kind; }

  // The compiled graph as text and as Graphviz (passes that ran, passes culled
  // and why, which transients share a texture).
  std::string dump() const;
  std::string dumpGraphviz() const;

 private:
  friend class PassBuilder;
  friend class PassResources;

  struct PassCallback {
    virtual ~PassCallback() = default;
    virtual void execute(PassResources& resources) = 0;
  };
  template <class Data, class Execute>
  struct TypedPass final : PassCallback {
    explicit TypedPass(Execute&& e) : execute_(std::forward<Execute>(e)) {}
    void execute(PassResources& resources) override { execute_(data, resources); }
    Data data{};
    std::decay_t<Execute> execute_;
  };

  struct Version {
    int writer = -1;  // pass index, -1: version 0 of a resource (imported content or nothing)
    std::vector<std::uint32_t> readers;
  };
  struct Resource {
    std::string name;
    bool imported = false;
    TextureDesc desc;
    const gpu::Texture2D* externalTexture = nullptr;
    const gpu::Framebuffer* externalFramebuffer = nullptr;
    int creator = -1;
    std::vector<Version> versions{1};
    std::vector<std::uint32_t> outputVersions;  // from markOutput
    // A buffer (its reads and writes are Textures inside the graph: see Buffer).
    bool isBuffer = false;
    BufferDesc bufferDesc;
    const gpu::Buffer* externalBuffer = nullptr;
    bool uploaded = false;  // uploadBuffer: version 0 holds `content`
    std::vector<std::byte> content;
    // A layer of a history (index into histories_), last frame's or this
    // frame's: neither pooled nor an output.
    int history = -1;
    std::size_t layer = 0;
    bool historyPrevious = false;
  };
  struct HistoryUse {
    History* history = nullptr;
    std::vector<std::uint32_t> previous, next;  // resources, one per layer
    int writer = -1;
    std::function<void()> onAdvance;
  };
  struct Need {
    Texture texture;
    TextureNeeds needs;
  };
  struct BufferNeed {
    Texture buffer;  // the buffer's reference inside the graph
    BufferNeeds needs;
  };
  struct Pass {
    std::string name;
    PassKind kind = PassKind::other;
    std::vector<Texture> reads;  // of both kinds (see Buffer)
    std::vector<Need> needs;
    std::vector<BufferNeed> bufferNeeds;
    std::vector<Texture> writes;  // the new versions
    std::vector<std::uint32_t> creates;
    bool sideEffect = false;
    bool keep = false;
    std::unique_ptr<PassCallback> callback;
  };

  std::uint32_t beginPass(const std::string& name, PassKind kind,
                          std::unique_ptr<PassCallback> callback);
  bool checkHistory(std::uint32_t pass, HistoryHandle history, const char* action);
  bool checkHandle(std::uint32_t pass, Texture texture, const char* action,
                   const char* kind = "texture");
  std::uint32_t addResource(Resource resource);
  bool isOutputVersion(const Resource& resource, std::uint32_t version) const;
  std::string versionName(std::uint32_t resource, std::uint32_t version) const;
  core::Result<void> validate(const GraphLimits& limits) const;
  void checkNeeds(std::vector<std::string>& errors) const;
  void cull(std::vector<bool>& live);
  void cullFrom(const std::vector<bool>& roots, std::vector<bool>& live);
  std::string cullReason(std::uint32_t pass) const;
  void validateHistories(const GraphLimits& limits, std::vector<std::string>& errors) const;
  void assignTextures(const std::vector<bool>& live);
  const gpu::Texture2D* physicalTexture(std::uint32_t resource) const;
  const gpu::Buffer* physicalBuffer(std::uint32_t resource) const;

  std::uint32_t id_;
  glm::ivec2 outputSize_;
  std::vector<Resource> resources_;
  std::vector<Pass> passes_;
  std::vector<HistoryUse> histories_;
  std::vector<std::string> setupErrors_;
  CompiledGraph compiled_;
  bool compiledOk_ = false;
  std::vector<int> slotOfResource_;            // -1 when not a live transient
  std::vector<gpu::Texture2D*> slotTextures_;  // during and after execute
  std::vector<gpu::Buffer*> slotBuffers_;      // likewise, for buffers
};

template <class Data, class Setup, class Execute>
const Data& RenderGraph::addPass(const std::string& name, PassKind kind, Setup&& setup,
                                 Execute&& execute) {
  auto callback = std::make_unique<TypedPass<Data, Execute>>(std::forward<Execute>(execute));
  Data& data = callback->data;
  const std::uint32_t pass = beginPass(name, kind, std::move(callback));
  PassBuilder builder(*this, pass);
  setup(builder, data);
  return data;
}

}  // namespace fovea::graph
