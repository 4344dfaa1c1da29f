#include "engine/passes/ao_temporal.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "engine/ao/view_position.hpp"
#include "engine/gpu/framebuffer.hpp"
#include "engine/passes/ao_input.hpp"
#include "engine/passes/ssao.hpp"

namespace fovea::passes {

AoHistory::AoHistory()
    : frames_(
          "ao history",
          {{"ao history", graph::TextureDesc::sameAsOutput(gpu::TextureFormat::rgba32f)},
           {"ao history input", graph::TextureDesc::sameAsOutput(gpu::TextureFormat::rgba16f)}}) {}

std::function<void()> AoHistory::recordCamera(const glm::mat4& view, const glm::mat4& projection) {
  return [this, view, projection] {
    view_ = view;
    projection_ = projection;
  };
}

namespace {

core::Result<void> checkSettings(const AoTemporalSettings& s) {
  if (s.historySamples < 0)
    return core::fail("AO temporal: history cap ", s.historySamples,
                      " samples; expected 0 (Nmax) or more");
  if (!(s.depthTolerance > 0.0f) || !std::isfinite(s.depthTolerance))
    return core::fail("AO temporal: depth tolerance ", s.depthTolerance,
                      " is not a positive finite fraction of the view depth");
  if (!(s.normalCosMin >= -1.0f && s.normalCosMin <= 1.0f))
    return core::fail("AO temporal: normal cosine ", s.normalCosMin, " is outside [-1, 1]");
  if (s.frameSampleDivisor < 1)
    return core::fail("AO temporal: frame sample divisor ", s.frameSampleDivisor,
                      "; expected 1 (off) or more");
  return {};
}

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

}  // namespace

gpu::ShaderProgramDesc aoTemporalProgram(bool rateTiles, bool frameSamples) {
  gpu::ShaderProgramDesc program = gpu::fullscreenProgram("ao_temporal", "ao_temporal.frag");
  if (rateTiles) {
    program.name += "_rate_tiles";
    program.defines.push_back({"RATE_TILES", "1"});
  }
  if (frameSamples) {
    program.name += "_frame_samples";
    program.defines.push_back({"FRAME_SAMPLES", "1"});
  }
  return program;
}

gpu::ShaderProgramDesc aoReprojectProgram(bool rateTiles) {
  gpu::ShaderProgramDesc program = gpu::fullscreenProgram("ao_reproject", "ao_reproject.frag");
  if (rateTiles) {
    program.name += "_rate_tiles";
    program.defines.push_back({"RATE_TILES", "1"});
  }
  return program;
}

namespace {

foveation::SampleBudget budgetOf(const AoTemporalInputs& inputs) {
  return inputs.budget ? *inputs.budget
                       : foveation::uniformSampleBudget(std::max(1, inputs.sampleCount));
}

// The checks both passes make, and the history in this graph (imported once
// however many passes read it; a new size drops its content here).
core::Result<graph::HistoryHandle> prepare(graph::RenderGraph& graph,
                                           const AoTemporalInputs& inputs,
                                           const AoTemporalSettings& settings, AoHistory& history) {
  if (!inputs.aoInput.valid()) return core::fail("AO temporal: needs the decoded AO input");
  if (auto ok = checkSettings(settings); !ok) return std::unexpected(ok.error());
  if (auto p = ao::reversedZProjection(inputs.projection); !p)
    return core::prefixed(p.error(), "AO temporal: ");
  if (!finite(inputs.view)) return core::fail("AO temporal: the view matrix is not finite");
  if (!inputs.budget && inputs.sampleCount < 1)
    return core::fail("AO temporal: sample count ", inputs.sampleCount, "; expected at least 1");
  const foveation::SampleBudget budget = budgetOf(inputs);
  if (budget.maxSamples < 1 || budget.minSamples > budget.maxSamples)
    return core::fail("AO temporal: sample budget [", budget.minSamples, ", ", budget.maxSamples,
                      "] is not a range of at least 1 sample");
  if (inputs.rateTiles.valid() && inputs.rateTileSizePx < 1)
    return core::fail("AO temporal: rate tile size ", inputs.rateTileSizePx,
                      " px; expected at least 1");
  return graph.importHistory(history.frames());
}

// The uniforms of ao_reproject.glsl, foveation.glsl and ao_input.glsl.
struct ReprojectionUniforms {
  foveation::SampleBudget budget;
  glm::mat4 projection{1.0f}, lastViewFromView{1.0f};
  bool usable = false;
  float cap = 1.0f;
  float fullQuality = 1.0f;
  AoTemporalSettings settings;
  int tileSizePx = 16;

  void set(const gpu::Program& program, glm::ivec2 size) const {
    setAoInputUniforms(program, projection, size);
    setFoveationUniforms(program, budget);
    program.set("lastViewFromView", lastViewFromView);
    program.set("historyValid", usable ? 1 : 0);
    program.set("historyCap", cap);
    program.set("fullQualitySamples", fullQuality);
    program.set("depthTolerance", settings.depthTolerance);
    program.set("normalCosMin", settings.normalCosMin);
    program.set("frameSampleDivisor", static_cast<float>(settings.frameSampleDivisor));
    program.set("aoRateTileSizePx", tileSizePx);
  }
};

ReprojectionUniforms reprojection(const AoTemporalInputs& inputs,
                                  const AoTemporalSettings& settings, const AoHistory& history) {
  // In double: the camera may be far from the origin.
  const glm::mat4 lastViewFromView(glm::dmat4(history.lastView()) *
                                   glm::inverse(glm::dmat4(inputs.view)));
  return {
      budgetOf(inputs),
      inputs.projection,
      lastViewFromView,
      history.usableWith(inputs.projection),
      static_cast<float>(aoTemporalCap(inputs, settings)),
      static_cast<float>(inputs.fullQualitySamples > 0
                             ? std::min(inputs.fullQualitySamples, aoTemporalCap(inputs, settings))
                             : aoTemporalCap(inputs, settings)),
      settings,
      inputs.rateTileSizePx};
}

}  // namespace

int aoTemporalCap(const AoTemporalInputs& inputs, const AoTemporalSettings& settings) {
  return settings.historySamples > 0 ? settings.historySamples : budgetOf(inputs).maxSamples;
}

AoFrameReduction aoFrameReduction(graph::Texture historyCount, const AoTemporalInputs& inputs,
                                  const AoTemporalSettings& settings) {
  return {historyCount, aoTemporalCap(inputs, settings), settings.frameSampleDivisor,
          inputs.fullQualitySamples};
}

core::Result<graph::Texture> addAoReprojectPass(graph::RenderGraph& graph,
                                                gpu::ShaderLibrary& shaders,
                                                const AoTemporalInputs& inputs,
                                                const AoTemporalSettings& settings,
                                                AoHistory& history) {
  if (!settings.enabled || settings.frameSampleDivisor < 2)
    return core::fail(
        "AO reproject: only for temporal accumulation with a frame sample divisor "
        "of 2 or more (enabled ",
        settings.enabled, ", divisor ", settings.frameSampleDivisor, ")");
  auto frames = prepare(graph, inputs, settings, history);
  if (!frames) return std::unexpected(frames.error());
  const bool rateTiles = inputs.rateTiles.valid();
  auto program = shaders.program(aoReprojectProgram(rateTiles));
  if (!program) return std::unexpected(program.error());
  struct ReprojectData {
    graph::Texture aoInput, lastHistory, lastGeometry, tiles, count;
  };
  const auto& data = graph.addPass<ReprojectData>(
      "ao reproject", graph::PassKind::aoReproject,
      [&](graph::PassBuilder& b, ReprojectData& d) {
        d.aoInput =
            b.read(inputs.aoInput, {.format = gpu::TextureFormat::rgba32f, .outputSize = true});
        d.lastHistory = b.readHistory(*frames, AoHistory::accumulationLayer);
        d.lastGeometry = b.readHistory(*frames, AoHistory::geometryLayer);
        if (rateTiles) d.tiles = b.read(inputs.rateTiles, {.format = gpu::TextureFormat::r32ui});
        d.count = b.write(b.create("ao history count",
                                   graph::TextureDesc::sameAsOutput(gpu::TextureFormat::r16f)));
      },
      [program = *program, uniforms = reprojection(inputs, settings, history)](
          const ReprojectData& d, graph::PassResources& r) {
        r.framebuffer({d.count}).bind();
        glBindTextureUnit(0, r.texture(d.aoInput).id());
        glBindTextureUnit(2, r.texture(d.lastHistory).id());
        glBindTextureUnit(3, r.texture(d.lastGeometry).id());
        if (d.tiles.valid()) glBindTextureUnit(4, r.texture(d.tiles).id());
        uniforms.set(*program, r.size(d.count));
        program->use();
        r.drawFullscreenTriangle();
      });
  return data.count;
}

core::Result<AoTemporalOutputs> addAoTemporalPass(graph::RenderGraph& graph,
                                                  gpu::ShaderLibrary& shaders,
                                                  const AoTemporalInputs& inputs,
                                                  const AoTemporalSettings& settings,
                                                  AoHistory& history) {
  if (!settings.enabled) return AoTemporalOutputs{inputs.ao, {}};
  if (!inputs.ao.valid()) return core::fail("AO temporal accumulation needs the AO to accumulate");
  auto frames = prepare(graph, inputs, settings, history);
  if (!frames) return std::unexpected(frames.error());
  const bool frameSamples = settings.frameSampleDivisor > 1;
  if (frameSamples && !inputs.historyCount.valid())
    return core::fail("AO temporal: frame sample divisor ", settings.frameSampleDivisor,
                      " needs the history count of addAoReprojectPass");
  const bool rateTiles = inputs.rateTiles.valid();
  auto program = shaders.program(aoTemporalProgram(rateTiles, frameSamples));
  if (!program) return std::unexpected(program.error());

  struct TemporalData {
    graph::Texture aoInput, ao, lastHistory, lastGeometry, tiles, count;
    graph::Texture out, weight, history, geometry;
  };
  const auto& data = graph.addPass<TemporalData>(
      "ao temporal", graph::PassKind::aoTemporal,
      [&](graph::PassBuilder& b, TemporalData& d) {
        d.aoInput =
            b.read(inputs.aoInput, {.format = gpu::TextureFormat::rgba32f, .outputSize = true});
        d.ao = b.read(inputs.ao, {.format = gpu::TextureFormat::r16f, .outputSize = true});
        d.lastHistory = b.readHistory(*frames, AoHistory::accumulationLayer);
        d.lastGeometry = b.readHistory(*frames, AoHistory::geometryLayer);
        if (rateTiles) d.tiles = b.read(inputs.rateTiles, {.format = gpu::TextureFormat::r32ui});
        if (frameSamples)
          d.count =
              b.read(inputs.historyCount, {.format = gpu::TextureFormat::r16f, .outputSize = true});
        const auto r16f = graph::TextureDesc::sameAsOutput(gpu::TextureFormat::r16f);
        d.out = b.write(b.create("ao temporal", r16f));
        d.weight = b.write(b.create("ao history weight", r16f));
        // The graph advances the history after the frame, recording the camera.
        const std::vector<graph::Texture> next =
            b.writeHistory(*frames, history.recordCamera(inputs.view, inputs.projection));
        if (next.size() == 2) {
          d.history = next[AoHistory::accumulationLayer];
          d.geometry = next[AoHistory::geometryLayer];
        }
      },
      [program = *program, uniforms = reprojection(inputs, settings, history)](
          const TemporalData& d, graph::PassResources& r) {
        r.framebuffer({d.out, d.weight, d.history, d.geometry}).bind();
        glBindTextureUnit(0, r.texture(d.aoInput).id());
        glBindTextureUnit(1, r.texture(d.ao).id());
        glBindTextureUnit(2, r.texture(d.lastHistory).id());
        glBindTextureUnit(3, r.texture(d.lastGeometry).id());
        if (d.tiles.valid()) glBindTextureUnit(4, r.texture(d.tiles).id());
        if (d.count.valid()) glBindTextureUnit(5, r.texture(d.count).id());
        uniforms.set(*program, r.size(d.out));
        program->use();
        r.drawFullscreenTriangle();
      });
  return AoTemporalOutputs{data.out, data.weight};
}

}  // namespace fovea::passes
