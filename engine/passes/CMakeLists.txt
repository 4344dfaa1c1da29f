target_sources(fovea_engine PRIVATE shader_catalog.cpp)
