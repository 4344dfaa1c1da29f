#include "tests/gpu/passes_deferred/deferred_test_scene.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/render/collect_draws.hpp"
#include "engine/scene/material.hpp"
#include "engine/scene/mesh_renderer.hpp"
#include "engine/scene/transform.hpp"

namespace fovea::test {

scene::MeshData makeQuad(float size) {
  scene::MeshData mesh;
  mesh.name = "quad";
  const float h = 0.5f * size;
  mesh.vertices = {{{-h, -h, 0}, {0, 0, 1}, {0, 0}},
                   {{h, -h, 0}, {0, 0, 1}, {1, 0}},
                   {{h, h, 0}, {0, 0, 1}, {1, 1}},
                   {{-h, h, 0}, {0, 0, 1}, {0, 1}}};
  mesh.indices = {0, 1, 2, 0, 2, 3};
  mesh.hasUvs = true;
  scene::computeBounds(mesh);
  return mesh;
}

scene::MeshData makeSphere(float radius, int rings, int segments) {
  scene::MeshData mesh;
  mesh.name = "sphere";
  const double pi = std::numbers::pi;
  for (int r = 0; r <= rings; ++r) {
    const double theta = pi * r / rings;
    for (int s = 0; s <= segments; ++s) {
      const double phi = 2.0 * pi * s / segments;
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta),
                        -std::sin(theta) * std::sin(phi));
      mesh.vertices.push_back(
          {n * radius, n, {static_cast<float>(s) / segments, static_cast<float>(r) / rings}});
    }
  }
  const auto index = [&](int r, int s) {
    return static_cast<std::uint32_t>(r * (segments + 1) + s);
  };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      // Counter-clockwise seen from outside.
      mesh.indices.insert(mesh.indices.end(), {index(r, s), index(r + 1, s), index(r + 1, s + 1),
                                               index(r, s), index(r + 1, s + 1), index(r, s + 1)});
    }
  mesh.hasUvs = true;
  scene::computeBounds(mesh);
  return mesh;
}

scene::MaterialHandle TestScene::addMaterial(glm::vec3 diffuse, glm::vec3 specular,
                                             float shininess) {
  scene::Material material;
  material.name = "test material";
  material.diffuseColor = diffuse;
  material.specularColor = specular;
  material.shininess = shininess;
  return assets.add(material);
}

ecs::Entity TestScene::add(scene::MeshHandle mesh, scene::MaterialHandle material,
                           glm::vec3 translation, glm::quat rotation, glm::vec3 scale) {
  const ecs::Entity e = world.create();
  auto& transform = world.emplace<scene::Transform>(e);
  transform.translation = translation;
  transform.rotation = rotation;
  transform.scale = scale;
  auto& renderer = world.emplace<scene::MeshRenderer>(e);
  renderer.mesh = mesh;
  renderer.material = material;
  renderer.localBounds = assets.mesh(mesh).bounds;
  return e;
}

reference::ReferenceLightingParams referenceLightingParams(const passes::LightingSettings& settings,
                                                           const render::SceneLights& lights,
                                                           const glm::mat4& projection) {
  reference::ReferenceLightingParams params;
  params.projection = projection;
  params.ambient = settings.ambient;
  params.skyColor = settings.skyColor;
  params.aoOnAllTerms = settings.aoOnAllTerms;
  params.specular = settings.specular;
  params.minLightDistanceM = settings.minLightDistanceM;
  for (const auto& d : lights.directional)
    params.directional.push_back({d.directionView, d.radiance});
  for (const auto& p : lights.points)
    params.points.push_back(
        {p.positionView, p.rangeM, p.radiance, p.spotDirectionView, p.cosInner, p.cosOuter});
  return params;
}

void TestScene::addFloorAndSphere() {
  const auto floor = assets.add(makeQuad(30.0f));
  const auto sphere = assets.add(makeSphere(1.0f, 24, 48));
  add(floor, addMaterial({0.6f, 0.55f, 0.5f}, glm::vec3(0.04f), 16.0f), {0, -1, -5},
      glm::angleAxis(-1.2f, glm::vec3(1, 0, 0)));
  add(sphere, addMaterial({0.2f, 0.4f, 0.9f}, glm::vec3(0.5f), 64.0f), {0.3f, 0, -5});
}

void TestScene::update() {
  scene::updateWorldTransforms(world);
  scene::updateWorldBounds(world);
}

double angleDeg(const glm::dvec3& a, const glm::dvec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 180.0 / std::numbers::pi;
}

glm::dvec3 viewRay(int x, int y, int width, int height, double verticalFovRad) {
  const double t = std::tan(0.5 * verticalFovRad);
  const double aspect = static_cast<double>(width) / height;
  const double ndcX = (x + 0.5) / width * 2.0 - 1.0;
  const double ndcY = (y + 0.5) / height * 2.0 - 1.0;
  return {ndcX * aspect * t, ndcY * t, -1.0};
}

passes::GBufferInputs TestScene::gbufferInputs(bool useTextures) {
  auto uploaded = render::uploadDraws(
      render::collectGBufferDraws(world, assets, projection * view, useTextures), assets, gpu);
  EXPECT_TRUE(uploaded) << uploaded.error().message;
  draws = uploaded ? std::move(*uploaded) : render::DrawList{};
  return {draws, view, projection};
}

}  // namespace fovea::test
