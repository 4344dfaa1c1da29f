#pragma once
// Shared by the cathedral's builders: materials, the list of parts being
// built (unwelded), and a deterministic random source.
#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "engine/scene/gltf_export.hpp"
#include "tools/assets/solid.hpp"

namespace fovea::assets::cathedral {

enum Material : int {
  stone,
  floorStone,
  wood,
  cloth,
  bookCover,
  wax,
  flame,
  brass,
  lampGlass,
  materialCount
};

std::vector<scene::ExportMaterial> cathedralMaterials();

// Solids grouped by part (node) name, in the order parts first appear.
class PartList {
 public:
  void add(const std::string& part, Material material, TriangleList solid);
  struct Pending {
    std::string name;
    Material material;
    std::vector<TriangleList> solids;
  };
  const std::vector<Pending>& parts() const { return parts_; }

 private:
  std::vector<Pending> parts_;
  std::map<std::string, std::size_t> index_;
};

// std::uniform_real_distribution differs between standard libraries; this
// maps mt19937_64's specified output to [lo, hi) by hand, so a seed gives the
// same cathedral everywhere.
class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }
  int below(int n) { return static_cast<int>(uniform(0.0, n)); }

 private:
  std::mt19937_64 engine_;
};

struct BuildContext {
  PartList& parts;
  std::vector<scene::ExportPointLight>& lights;
  SeededRandom& random;
  double detail;
};

// Floor, facade, arcades, clerestory, aisles, vaults, choir and apse.
void buildStructure(BuildContext& context);
// Chancel steps and platform, altar, pews and hymn books.
void buildFurniture(BuildContext& context);
// Candles on the altar and on stands, hanging lamps; each adds its light.
void buildLights(BuildContext& context);

}  // namespace fovea::assets::cathedral
