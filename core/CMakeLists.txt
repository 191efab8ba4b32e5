# posekit_core: transforms, Euler angles, joints, skeletons, poses and mirroring, FK, animation
# curves and clips, and ray/box geometry. GLM and the standard library only in its interface; no
# OpenGL, no windowing, no UI. FK and the batched trigonometry of
# animation sampling (src/math/batch_trig.cpp) are built with Google Highway (libhwy) for run-time
# dispatch between instruction sets, linked PRIVATE: no public header mentions it. The file formats are
# posekit_io, below.
add_library(posekit_core
  src/math/transform.cpp
  src/math/euler.cpp
  src/math/batch_trig.cpp
  src/joint/joint_type.cpp
  src/joint/joint_motion.cpp
  src/joint/swing_twist.cpp
  src/skeleton/skeleton.cpp
  src/skeleton/skeleton_builder.cpp
  src/pose/pose.cpp
  src/pose/mirror.cpp
  src/pose/randomize.cpp
  src/pose/slerp_joint.cpp
  src/pose/blend.cpp
  src/fk/forward_kinematics.cpp
  src/fk/fk_explain.cpp
  src/ik/ik_solver.cpp
  src/ik/two_bone.cpp
  src/animation/curve.cpp
  src/animation/animation.cpp
  src/animation/euler_tools.cpp
  src/animation/breakdown.cpp
  src/geometry/ray_box.cpp
  src/geometry/bounds.cpp
  src/geometry/box_overlap.cpp
  src/text/number_text.cpp
)
add_library(posekit::core ALIAS posekit_core)
target_include_directories(posekit_core PUBLIC include PRIVATE src)
find_package(PkgConfig REQUIRED)
pkg_check_modules(HWY REQUIRED IMPORTED_TARGET libhwy)
target_link_libraries(posekit_core PUBLIC glm::glm PRIVATE PkgConfig::HWY posekit_warnings)
# No fused multiply-adds in FK, where the compiler could otherwise contract on the FMA targets only:
# every target then computes the same roundings and gives the same results.
set(fk_options -ffp-contract=off)
if(POSEKIT_FUZZ)
  # The fuzzers never call FK, and its templates (per motion, Euler order and rest rotation, for
  # every Highway target) took clang 14 minutes and 5.6 GB under -O2 -g with the sanitizers.
  list(APPEND fk_options -O0 -g0)
endif()
set_source_files_properties(src/fk/forward_kinematics.cpp PROPERTIES COMPILE_OPTIONS "${fk_options}")

# posekit_io: the file formats, on top of core. nlohmann-json and urdfdom (with the TinyXML and
# console_bridge it is built on) stay private to it.
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom tinyxml console_bridge)
add_library(posekit_io
  src/io/load_error.cpp
  src/io/file.cpp
  src/io/parse_number.cpp
  src/io/json_support.cpp
  src/io/rig_json.cpp
  src/io/pose_json.cpp
  src/io/anim_json.cpp
  src/io/world_json.cpp
  src/io/file_format.cpp
  src/io/bvh_reader.cpp
  src/io/import_scale.cpp
  src/io/export_frames.cpp
  src/io/bvh_writer.cpp
  src/io/interchange.cpp
  src/io/lint.cpp
  src/io/local_tracks.cpp
  src/io/gltf_export.cpp
  src/io/urdf_import.cpp
)
add_library(posekit::io ALIAS posekit_io)
target_include_directories(posekit_io PUBLIC include PRIVATE src)
target_link_libraries(posekit_io PUBLIC posekit_core PRIVATE nlohmann_json::nlohmann_json PkgConfig::URDFDOM posekit_warnings)
# The glTF export's local translations repeat FK's operations to give its results bit for bit, so
# without fused multiply-adds as FK is.
set_source_files_properties(src/io/local_tracks.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
