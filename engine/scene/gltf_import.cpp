// glTF → World. Works in two steps so that a broken file changes nothing:
// plan (read and validate every node, mesh, material and image into local
// vectors), then commit (append the assets, create the entities).
#include "engine/scene/gltf_import.hpp"

#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include "engine/core/log.hpp"
#include "engine/ecs/world.hpp"
#include "engine/scene/camera.hpp"
#include "engine/scene/gltf_model.hpp"
#include "engine/scene/light.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/node_name.hpp"
#include "engine/scene/scene_assets.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::scene {
namespace {

using gltf::describe;
using gltf::Source;

struct PlannedDraw {
  std::size_t mesh;      // into Plan::meshes
  std::size_t material;  // into Plan::materials
};

struct PlannedNode {
  int node;
  int parent;  // index into Plan::nodes, -1 for a root
  Transform transform;
  std::vector<PlannedDraw> draws;
  std::optional<Camera> camera;
  std::optional<Light> light;
};

struct PlannedMaterial {
  Material material;
  int texture = -1;  // into Plan::textures
};

struct Plan {
  std::vector<PlannedNode> nodes;
  std::vector<MeshData> meshes;
  std::vector<PlannedMaterial> materials;
  std::vector<TextureData> textures;
  std::map<int, std::vector<std::pair<std::size_t, int>>> meshCache;  // mesh → (data, material)
  std::map<std::pair<int, bool>, std::size_t> materialCache;          // (material, textured)
  std::map<int, std::size_t> textureCache;                            // image → texture
  std::vector<std::string> warnings;
};

class Planner {
 public:
  explicit Planner(const Source& source) : source_(source), model_(source.model) {}

  core::Result<Plan> run() {
    plan_.warnings = source_.warnings;
    auto roots = rootNodes();
    if (!roots) return std::unexpected(roots.error());
    if (auto walked = walk(*roots); !walked) return std::unexpected(walked.error());
    for (PlannedNode& planned : plan_.nodes) {
      if (auto filled = fill(planned); !filled) return std::unexpected(filled.error());
    }
    return std::move(plan_);
  }

 private:
  template <class... Parts>
  std::unexpected<core::Error> fail(const Parts&... parts) const {
    return core::fail(source_.file, ": ", parts...);
  }

  core::Result<std::vector<int>> rootNodes() const {
    if (model_.scenes.empty()) {
      // No scene: every node that is nobody's child is a root.
      std::vector<bool> isChild(model_.nodes.size(), false);
      for (const auto& node : model_.nodes) {
        for (int child : node.children) {
          if (child >= 0 && static_cast<std::size_t>(child) < isChild.size()) isChild[child] = true;
        }
      }
      std::vector<int> roots;
      for (std::size_t n = 0; n < isChild.size(); ++n) {
        if (!isChild[n]) roots.push_back(static_cast<int>(n));
      }
      return roots;
    }
    const int scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
    if (static_cast<std::size_t>(scene) >= model_.scenes.size()) {
      return fail("default scene ", scene, " does not exist (", model_.scenes.size(), " scenes)");
    }
    return model_.scenes[scene].nodes;
  }

  // Depth-first, parents before children; glTF requires the nodes to form
  // trees, so a node met twice is an error (cycle or shared child).
  core::Result<void> walk(const std::vector<int>& roots) {
    std::vector<bool> seen(model_.nodes.size(), false);
    std::vector<std::pair<int, int>> stack;  // (node, parent plan index)
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back({*it, -1});
    while (!stack.empty()) {
      const auto [node, parent] = stack.back();
      stack.pop_back();
      if (node < 0 || static_cast<std::size_t>(node) >= model_.nodes.size()) {
        const std::string from = parent < 0 ? std::string("the scene")
                                            : describe("node", plan_.nodes[parent].node,
                                                       model_.nodes[plan_.nodes[parent].node].name);
        return fail(from, " refers to node ", node, ", which does not exist (", model_.nodes.size(),
                    " nodes)");
      }
      if (seen[node]) {
        return fail(describe("node", node, model_.nodes[node].name),
                    " is reached twice (a cycle or a shared child); glTF nodes must form trees");
      }
      seen[node] = true;
      const int self = static_cast<int>(plan_.nodes.size());
      plan_.nodes.push_back(PlannedNode{node, parent, {}, {}, {}, {}});
      const auto& children = model_.nodes[node].children;
      for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back({*it, self});
    }
    return {};
  }

  core::Result<void> fill(PlannedNode& planned) {
    const tinygltf::Node& node = model_.nodes[planned.node];
    const std::string what = describe("node", planned.node, node.name);
    if (auto t = nodeTransform(node, what); !t) {
      return std::unexpected(t.error());
    } else {
      planned.transform = *t;
    }
    if (node.mesh >= 0) {
      if (static_cast<std::size_t>(node.mesh) >= model_.meshes.size()) {
        return fail(what, ": mesh ", node.mesh, " does not exist (", model_.meshes.size(),
                    " meshes)");
      }
      auto draws = meshDraws(node.mesh);
      if (!draws) return std::unexpected(draws.error());
      planned.draws = std::move(*draws);
    }
    if (node.camera >= 0) {
      if (static_cast<std::size_t>(node.camera) >= model_.cameras.size()) {
        return fail(what, ": camera ", node.camera, " does not exist (", model_.cameras.size(),
                    " cameras)");
      }
      auto camera = convertCamera(node.camera);
      if (!camera) return std::unexpected(camera.error());
      planned.camera = *camera;
    }
    auto light = nodeLight(node, what);
    if (!light) return std::unexpected(light.error());
    planned.light = *light;
    return {};
  }

  core::Result<Transform> nodeTransform(const tinygltf::Node& node, const std::string& what) const {
    Transform t;
    auto allFinite = [](const std::vector<double>& v) {
      for (double x : v) {
        if (!std::isfinite(x)) return false;
      }
      return true;
    };
    if (!node.matrix.empty()) {
      if (node.matrix.size() != 16 || !allFinite(node.matrix)) {
        return fail(what, ": matrix must be 16 finite numbers, found ", node.matrix.size());
      }
      glm::mat4 m;
      for (int i = 0; i < 16; ++i) m[i / 4][i % 4] = static_cast<float>(node.matrix[i]);
      if (!decomposeTrs(m, t)) {
        return fail(what, ": matrix is not a translation-rotation-scale (singular)");
      }
      return t;
    }
    auto check = [&](const std::vector<double>& v, std::size_t n,
                     const char* key) -> core::Result<void> {
      if (!v.empty() && (v.size() != n || !allFinite(v))) {
        return fail(what, ": ", key, " must be ", n, " finite numbers, found ", v.size());
      }
      return {};
    };
    if (auto r = check(node.translation, 3, "translation"); !r) return std::unexpected(r.error());
    if (auto r = check(node.rotation, 4, "rotation"); !r) return std::unexpected(r.error());
    if (auto r = check(node.scale, 3, "scale"); !r) return std::unexpected(r.error());
    if (!node.translation.empty()) {
      t.translation = {node.translation[0], node.translation[1], node.translation[2]};
    }
    if (!node.rotation.empty()) {
      // glTF stores (x, y, z, w); glm's constructor takes (w, x, y, z).
      t.rotation = glm::normalize(
          glm::quat(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                    static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2])));
    }
    if (!node.scale.empty()) t.scale = {node.scale[0], node.scale[1], node.scale[2]};
    return t;
  }

  core::Result<std::vector<PlannedDraw>> meshDraws(int meshIndex) {
    if (auto cached = plan_.meshCache.find(meshIndex); cached == plan_.meshCache.end()) {
      std::vector<std::pair<std::size_t, int>> entries;
      const tinygltf::Mesh& mesh = model_.meshes[meshIndex];
      for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
        const int mode = mesh.primitives[p].mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != -1) {
          plan_.warnings.push_back(
              core::concat(source_.file, ": ", describe("mesh", meshIndex, mesh.name),
                           " primitive ", p, ": mode ", mode, " is not triangles (4); skipped"));
          continue;
        }
        auto data = gltf::convertPrimitive(source_, meshIndex, static_cast<int>(p));
        if (!data) return std::unexpected(data.error());
        plan_.meshes.push_back(std::move(*data));
        entries.push_back({plan_.meshes.size() - 1, mesh.primitives[p].material});
      }
      plan_.meshCache[meshIndex] = std::move(entries);
    }
    std::vector<PlannedDraw> draws;
    for (const auto& [mesh, material] : plan_.meshCache[meshIndex]) {
      auto planned = plannedMaterial(material, plan_.meshes[mesh].hasUvs);
      if (!planned) return std::unexpected(planned.error());
      draws.push_back({mesh, *planned});
    }
    return draws;
  }

  // `textured` is false for meshes without UVs: they get the material without
  // its texture, since there is nothing to sample it with.
  core::Result<std::size_t> plannedMaterial(int materialIndex, bool textured) {
    const auto key = std::make_pair(materialIndex, textured);
    if (auto found = plan_.materialCache.find(key); found != plan_.materialCache.end()) {
      return found->second;
    }
    PlannedMaterial planned;
    if (materialIndex < 0) {
      planned.material.name = "default";  // grey Phong, see docs/scene-files.md
    } else {
      if (static_cast<std::size_t>(materialIndex) >= model_.materials.size()) {
        return fail("material ", materialIndex, " does not exist (", model_.materials.size(),
                    " materials)");
      }
      int image = -1;
      auto material = gltf::convertMaterial(source_, materialIndex, image);
      if (!material) return std::unexpected(material.error());
      planned.material = std::move(*material);
      if (image >= 0 && textured) {
        auto texture = plannedTexture(image);
        if (!texture) return std::unexpected(texture.error());
        planned.texture = static_cast<int>(*texture);
      }
    }
    plan_.materials.push_back(std::move(planned));
    plan_.materialCache[key] = plan_.materials.size() - 1;
    return plan_.materials.size() - 1;
  }

  core::Result<std::size_t> plannedTexture(int image) {
    if (auto found = plan_.textureCache.find(image); found != plan_.textureCache.end()) {
      return found->second;
    }
    auto texture = gltf::convertImage(source_, image);
    if (!texture) return std::unexpected(texture.error());
    plan_.textures.push_back(std::move(*texture));
    plan_.textureCache[image] = plan_.textures.size() - 1;
    return plan_.textures.size() - 1;
  }

  core::Result<Camera> convertCamera(int index) const {
    const tinygltf::Camera& camera = model_.cameras[index];
    const std::string what = describe("camera", index, camera.name);
    if (camera.type != "perspective") {
      return fail(what, ": type \"", camera.type,
                  "\", only perspective cameras are supported (reversed-Z infinite projection)");
    }
    const auto& p = camera.perspective;
    if (!(p.yfov > 0.0 && p.yfov < 3.14159) || !(p.znear > 0.0) || !std::isfinite(p.znear)) {
      return fail(what, ": yfov ", p.yfov, " and znear ", p.znear,
                  ", expected 0 < yfov < pi and znear > 0");
    }
    // zfar is ignored: the projection has an infinite far plane.
    return Camera{static_cast<float>(p.yfov), static_cast<float>(p.znear)};
  }

  core::Result<std::optional<Light>> nodeLight(const tinygltf::Node& node,
                                               const std::string& what) const {
    const auto extension = node.extensions.find("KHR_lights_punctual");
    if (extension == node.extensions.end()) return std::optional<Light>{};
    const tinygltf::Value& light = extension->second.Get("light");
    if (!light.IsNumber()) {
      return fail(what, ": KHR_lights_punctual has no numeric \"light\"");
    }
    const int index = light.GetNumberAsInt();
    if (index < 0 || static_cast<std::size_t>(index) >= model_.lights.size()) {
      return fail(what, ": KHR_lights_punctual light ", index, " does not exist (",
                  model_.lights.size(), " lights)");
    }
    const tinygltf::Light& source = model_.lights[index];
    const std::string lightWhat = describe("light", index, source.name);
    Light result;
    if (source.type == "directional") {
      result.type = LightType::directional;
    } else if (source.type == "point") {
      result.type = LightType::point;
    } else if (source.type == "spot") {
      result.type = LightType::spot;
      result.innerConeRad = static_cast<float>(source.spot.innerConeAngle);
      result.outerConeRad = static_cast<float>(source.spot.outerConeAngle);
    } else {
      return fail(lightWhat, ": type \"", source.type, "\", expected directional, point or spot");
    }
    if (!source.color.empty()) {
      if (source.color.size() != 3) {
        return fail(lightWhat, ": color has ", source.color.size(), " numbers, expected 3");
      }
      result.color = {source.color[0], source.color[1], source.color[2]};
    }
    result.intensity = static_cast<float>(source.intensity);
    result.rangeM = static_cast<float>(source.range);
    if (!std::isfinite(result.intensity) || result.intensity < 0 || !(result.rangeM >= 0)) {
      return fail(lightWhat, ": intensity ", source.intensity, " and range ", source.range,
                  ", expected finite and not negative");
    }
    return std::optional<Light>{result};
  }

  const Source& source_;
  const tinygltf::Model& model_;
  Plan plan_;
};

GltfImportResult commit(Plan& plan, ecs::World& world, SceneAssets& assets,
                        const GltfImportOptions& options, const tinygltf::Model& model) {
  GltfImportResult result;
  result.warnings = std::move(plan.warnings);
  for (const std::string& warning : result.warnings) core::logWarning(warning);

  std::vector<TextureHandle> textures;
  for (TextureData& t : plan.textures) textures.push_back(assets.add(std::move(t)));
  std::vector<MaterialHandle> materials;
  for (PlannedMaterial& m : plan.materials) {
    if (m.texture >= 0) m.material.diffuseTexture = textures[static_cast<std::size_t>(m.texture)];
    materials.push_back(assets.add(std::move(m.material)));
  }
  std::vector<MeshHandle> meshes;
  std::vector<Aabb> meshBounds;
  for (MeshData& m : plan.meshes) {
    meshBounds.push_back(m.bounds);
    meshes.push_back(assets.add(std::move(m)));
  }

  std::vector<ecs::Entity> entities;
  for (const PlannedNode& planned : plan.nodes) {
    const ecs::Entity e = world.create();
    entities.push_back(e);
    Transform transform = planned.transform;
    transform.parent =
        planned.parent >= 0 ? entities[static_cast<std::size_t>(planned.parent)] : options.parent;
    world.emplace<Transform>(e, transform);
    world.emplace<NodeName>(e, model.nodes[planned.node].name);
    if (planned.parent < 0) result.roots.push_back(e);
    // The first primitive draws on the node itself, further ones on children
    // with an identity transform (an entity has one MeshRenderer).
    for (std::size_t d = 0; d < planned.draws.size(); ++d) {
      const PlannedDraw& draw = planned.draws[d];
      ecs::Entity target = e;
      if (d > 0) {
        target = world.create();
        Transform identity;
        identity.parent = e;
        world.emplace<Transform>(target, identity);
        world.emplace<NodeName>(target, core::concat(model.nodes[planned.node].name, "/", d));
      }
      world.emplace<MeshRenderer>(target, meshes[draw.mesh], materials[draw.material],
                                  meshBounds[draw.mesh], Aabb{});
      ++result.meshRendererCount;
      result.triangleCount += assets.mesh(meshes[draw.mesh]).triangleCount();
    }
    if (planned.camera) {
      world.emplace<Camera>(e, *planned.camera);
      ++result.cameraCount;
    }
    if (planned.light) {
      world.emplace<Light>(e, *planned.light);
      ++result.lightCount;
    }
  }
  result.nodeCount = plan.nodes.size();
  return result;
}

// Everything is checked (the plan) before the World or the assets change.
core::Result<GltfImportResult> importSource(core::Result<gltf::Source> source, ecs::World& world,
                                            SceneAssets& assets, const GltfImportOptions& options) {
  if (!source) return std::unexpected(source.error());
  auto plan = Planner(*source).run();
  if (!plan) return std::unexpected(plan.error());
  return commit(*plan, world, assets, options, source->model);
}

}  // namespace

core::Result<GltfImportResult> importGltf(const std::filesystem::path& file, ecs::World& world,
                                          SceneAssets& assets, const GltfImportOptions& options) {
  return importSource(gltf::loadModel(file), world, assets, options);
}

core::Result<GltfImportResult> importGltfFromMemory(std::string_view bytes, const std::string& name,
                                                    ecs::World& world, SceneAssets& assets,
                                                    const GltfImportOptions& options) {
  return importSource(gltf::loadModelFromMemory(bytes, name), world, assets, options);
}

}  // namespace fovea::scene
