#pragma once
// Systems grouped by phase. run() calls every phase in Phase order and, inside
// a phase, the systems in the order they were added.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "engine/ecs/phase.hpp"

namespace fovea::ecs {

class World;

using SystemFunction = std::function<void(World&, double dtSec)>;

class Schedule {
 public:
  void add(Phase phase, std::string name, SystemFunction system);
  void run(World& world, double dtSec);
  void runPhase(Phase phase, World& world, double dtSec);
  // "phase/name" of every system in the order run() calls them (for tests and logs).
  std::vector<std::string> orderedNames() const;

 private:
  struct System {
    std::string name;
    SystemFunction function;
  };
  std::array<std::vector<System>, allPhases.size()> phases_;
};

}  // namespace fovea::ecs
