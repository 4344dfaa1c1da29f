target_sources(fovea_engine PRIVATE log.cpp file.cpp)

# core::dataDir() (data_dir.hpp), in two builds: fovea_engine links the
# source-tree one in the build tree and the installed one in an install
# (engine/CMakeLists.txt), so the engine's own objects hold no path and are
# installed as they are.
add_library(fovea_data_dir_source_tree STATIC data_dir_source_tree.cpp)
add_library(fovea_data_dir_installed STATIC data_dir_installed.cpp)
set_target_properties(fovea_data_dir_installed PROPERTIES EXPORT_NAME data_dir)
# Where share/fovea is seen from bin/ in the install layout (GNUInstallDirs).
file(RELATIVE_PATH data_dir_from_bin /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_DATADIR}/fovea)
target_compile_definitions(fovea_data_dir_source_tree PRIVATE
  FOVEA_SOURCE_TREE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(fovea_data_dir_installed PRIVATE
  FOVEA_DATA_DIR_FROM_BIN="${data_dir_from_bin}")
foreach(flavour fovea_data_dir_source_tree fovea_data_dir_installed)
  target_include_directories(${flavour} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${flavour} PRIVATE $<BUILD_INTERFACE:fovea_warnings>)
endforeach()
