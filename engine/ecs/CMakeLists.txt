# ecs: World, generational entities, sparse-set storage, views, resources.
target_sources(fovea_engine PRIVATE
  world.cpp)
