# ecs: World, generational entities, sparse-set storage, views, phases.
target_sources(fovea_engine PRIVATE
  world.cpp
  schedule.cpp)
