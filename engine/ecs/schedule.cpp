#include "engine/ecs/schedule.hpp"

#include <cstddef>
#include <utility>

namespace fovea::ecs {

void Schedule::add(Phase phase, std::string name, SystemFunction system) {
  phases_[static_cast<std::size_t>(phase)].push_back({std::move(name), std::move(system)});
}

void Schedule::runPhase(Phase phase, World& world, double dtSec) {
  // Index loop: a system may add another system to a later position.
  auto& systems = phases_[static_cast<std::size_t>(phase)];
  for (std::size_t i = 0; i < systems.size(); ++i) systems[i].function(world, dtSec);
}

void Schedule::run(World& world, double dtSec) {
  for (Phase phase : allPhases) runPhase(phase, world, dtSec);
}

std::vector<std::string> Schedule::orderedNames() const {
  std::vector<std::string> names;
  for (Phase phase : allPhases) {
    for (const System& system : phases_[static_cast<std::size_t>(phase)]) {
      names.push_back(std::string(phaseName(phase)) + "/" + system.name);
    }
  }
  return names;
}

}  // namespace fovea::ecs
