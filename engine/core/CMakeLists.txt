target_sources(fovea_engine PRIVATE log.cpp file.cpp)
