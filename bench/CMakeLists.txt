# bench/fk_bench: forward kinematics on every instruction-set target against a naive glm baseline
# and Orocos KDL (liborocos-kdl-dev, with Eigen), with Google Benchmark.
# Run it from a Release build; figures from other build types mean nothing.
# Google Benchmark is optional: without it a plain build skips the benchmarks rather than failing.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "bench: Google Benchmark (libbenchmark-dev) not found; the benchmarks are not built")
  return()
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(OROCOS_KDL REQUIRED IMPORTED_TARGET orocos-kdl)

add_executable(fk_bench
  fk_bench.cpp
  naive_fk.cpp
  kdl_fk.cpp
)
target_link_libraries(fk_bench PRIVATE posekit_io posekit_core benchmark::benchmark PkgConfig::OROCOS_KDL posekit_warnings)
# The human rig the benchmark loads; the POSEKIT_HUMAN_RIG environment variable overrides it.
target_compile_definitions(fk_bench PRIVATE
  POSEKIT_HUMAN_RIG_PATH="${PROJECT_SOURCE_DIR}/assets/rigs/human.json")

# bench/anim_bench: sampling a keyed human clip, alone and with FK, in playback and random order.
add_executable(anim_bench anim_bench.cpp)
target_link_libraries(anim_bench PRIVATE posekit_io posekit_core benchmark::benchmark posekit_warnings)
target_compile_definitions(anim_bench PRIVATE
  POSEKIT_HUMAN_RIG_PATH="${PROJECT_SOURCE_DIR}/assets/rigs/human.json")

# bench/render_bench: whole frames through EGL and OSMesa, beside a clear-only frame and bare instanced boxes.
if(POSEKIT_BUILD_APP)
  add_executable(render_bench render_bench.cpp)
  target_link_libraries(render_bench PRIVATE posekit_offscreen posekit_io benchmark::benchmark posekit_warnings)
  target_compile_definitions(render_bench PRIVATE POSEKIT_HUMAN_RIG_PATH="${PROJECT_SOURCE_DIR}/assets/rigs/human.json"
                             POSEKIT_WAVE_ANIM_PATH="${PROJECT_SOURCE_DIR}/assets/anims/wave.json")
endif()

# bench/trail_bench: motion trails of 10 joints over 241 frames (sampling + batched FK), as the
# window computes them each frame with View > Motion trails on.
if(POSEKIT_BUILD_APP)
  add_executable(trail_bench trail_bench.cpp)
  target_link_libraries(trail_bench PRIVATE posekit_editor posekit_scene posekit_io benchmark::benchmark posekit_warnings)
  target_compile_definitions(trail_bench PRIVATE POSEKIT_HUMAN_RIG_PATH="${PROJECT_SOURCE_DIR}/assets/rigs/human.json")
endif()

# bench/bvh_bench: BVH parse and export throughput on a generated 20,000-frame clip, beside plain
# number scanning and formatting.
add_executable(bvh_bench bvh_bench.cpp)
target_link_libraries(bvh_bench PRIVATE posekit_io posekit_core benchmark::benchmark posekit_warnings)
target_compile_definitions(bvh_bench PRIVATE
  POSEKIT_HUMAN_RIG_PATH="${PROJECT_SOURCE_DIR}/assets/rigs/human.json")

# bench/gltf_bench: glTF export of a 10,000-frame human clip, beside sampling + FK of the same frames.
add_executable(gltf_bench gltf_bench.cpp)
target_link_libraries(gltf_bench PRIVATE posekit_io posekit_core benchmark::benchmark posekit_warnings)
target_compile_definitions(gltf_bench PRIVATE
  POSEKIT_HUMAN_RIG_PATH="${PROJECT_SOURCE_DIR}/assets/rigs/human.json")

# bench/ik_bench: two-bone and DLS solves on the human arm, and the TRAC-IK protocol on the Panda
# beside Orocos KDL's ChainIkSolverPos_LMA (Debian's liborocos-kdl-dev) in the same process.
find_package(orocos_kdl REQUIRED)
add_executable(ik_bench ik_bench.cpp)
target_include_directories(ik_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(ik_bench PRIVATE posekit_io posekit_core ${orocos_kdl_LIBRARIES} benchmark::benchmark posekit_warnings)
target_compile_definitions(ik_bench PRIVATE
  POSEKIT_HUMAN_RIG_PATH="${PROJECT_SOURCE_DIR}/assets/rigs/human.json"
  POSEKIT_PANDA_URDF_PATH="${PROJECT_SOURCE_DIR}/tests/data/real/urdf/panda.urdf")
