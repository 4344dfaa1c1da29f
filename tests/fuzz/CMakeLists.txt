# Fuzz targets (docs/fuzz.md): <target>_fuzz.cpp defines LLVMFuzzerTestOneInput
# for one parser. Two builds use them:
# - the fuzz preset (FOVEA_FUZZ, clang-19): libFuzzer executables fuzz_<target>
#   with ASan + UBSan, over only the engine sources the parsers need;
# - every other build: fuzz_replay_<target>, the same target under a plain
#   driver (replay_main.cpp) that runs the kept inputs in
#   tests/data/fuzz/<target>/ as an ordinary ctest (no clang needed).
set(fovea_fuzz_targets gltf scene mesh mesh_ply mesh_obj mesh_stl opengaze pupil trace shader)
set(fovea_fuzz_data ${PROJECT_SOURCE_DIR}/tests/data/fuzz)

if(FOVEA_FUZZ)
  # Instrument everything built here; link libFuzzer's main into the targets only.
  add_compile_options(-O1 -g -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # libstdc++ 12's std::stable_sort calls its own get_temporary_buffer, which
  # it marks deprecated in C++23; clang reports that inside the library header.
  add_compile_options(-Wno-deprecated-declarations)

  # The rooms the parsers live in, and no more (the full engine would take
  # most of the fuzz build's time and add GL, OpenImageIO and Embree).
  set(engine ${PROJECT_SOURCE_DIR}/engine)
  add_library(fovea_fuzz_rooms STATIC
    ${engine}/core/file.cpp ${engine}/core/log.cpp ${engine}/core/data_dir_source_tree.cpp
    ${engine}/ecs/world.cpp
    ${engine}/anim/camera_path.cpp ${engine}/anim/camera_pose.cpp
    ${engine}/anim/centripetal_spline.cpp ${engine}/anim/speed_profile.cpp
    ${engine}/ao/ao_choice.cpp
    ${engine}/foveation/display_geometry.cpp
    ${engine}/gaze/opengaze_protocol.cpp ${engine}/gaze/pupil_protocol.cpp
    ${engine}/gaze/trace_file.cpp
    ${engine}/gpu/shader_source.cpp ${engine}/gpu/shader_log_mapping.cpp
    ${engine}/scene/aabb.cpp ${engine}/scene/camera.cpp ${engine}/scene/material.cpp
    ${engine}/scene/mesh_data.cpp ${engine}/scene/mesh_renderer.cpp ${engine}/scene/transform.cpp
    ${engine}/scene/gltf_accessor.cpp ${engine}/scene/gltf_import.cpp
    ${engine}/scene/gltf_image_loader.cpp ${engine}/scene/gltf_load.cpp
    ${engine}/scene/gltf_material.cpp
    ${engine}/scene/gltf_primitive.cpp ${engine}/scene/scene_description.cpp
    ${engine}/scene/scene_file.cpp ${engine}/scene/scene_instantiate.cpp
    ${engine}/scene/scene_json.cpp
    ${PROJECT_SOURCE_DIR}/tools/assets/mesh_reader.cpp ${PROJECT_SOURCE_DIR}/tools/assets/off_reader.cpp
    ${PROJECT_SOURCE_DIR}/tools/assets/ply_header.cpp ${PROJECT_SOURCE_DIR}/tools/assets/ply_reader.cpp
    ${PROJECT_SOURCE_DIR}/tools/assets/obj_reader.cpp ${PROJECT_SOURCE_DIR}/tools/assets/stl_reader.cpp
    ${PROJECT_SOURCE_DIR}/tools/assets/mesh_cleaning.cpp)
  target_include_directories(fovea_fuzz_rooms PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_definitions(fovea_fuzz_rooms PUBLIC
    GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL)
  set_property(SOURCE ${engine}/core/data_dir_source_tree.cpp APPEND PROPERTY
    COMPILE_DEFINITIONS FOVEA_SOURCE_TREE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(fovea_fuzz_rooms
    PUBLIC glm::glm nlohmann_json::nlohmann_json TinyGLTF::TinyGLTF msgpackc-cxx
           OpenMeshCore OpenMeshTools ZLIB::ZLIB Threads::Threads stb
    PRIVATE fovea_warnings)

  foreach(target ${fovea_fuzz_targets})
    add_executable(fuzz_${target} ${target}_fuzz.cpp)
    target_link_libraries(fuzz_${target} PRIVATE fovea_fuzz_rooms fovea_warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
  return()
endif()

# Besides the kept inputs, the project's own files that tools/fuzz.sh seeds
# with, where they are few and small.
set(seeds_gltf ${PROJECT_SOURCE_DIR}/tests/unit/scene/data ${PROJECT_SOURCE_DIR}/tests/unit/scene/data/broken
               ${PROJECT_SOURCE_DIR}/tests/data/scenes/quad.gltf)
set(seeds_scene ${PROJECT_SOURCE_DIR}/assets/scenes ${PROJECT_SOURCE_DIR}/tests/data/scenes)
foreach(target ${fovea_fuzz_targets})
  add_executable(fuzz_replay_${target} ${target}_fuzz.cpp replay_main.cpp)
  target_link_libraries(fuzz_replay_${target} PRIVATE fovea::engine fovea_warnings)
  target_include_directories(fuzz_replay_${target} PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME fuzz_replay_${target}
           COMMAND fuzz_replay_${target} ${fovea_fuzz_data}/${target} ${seeds_${target}})
  set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS unit)
endforeach()
foreach(target mesh mesh_ply mesh_obj mesh_stl)
  target_link_libraries(fuzz_replay_${target} PRIVATE fovea_assets)
endforeach()
