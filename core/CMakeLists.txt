# posekit_core: transforms, Euler angles, joints, skeletons, poses, FK, and the file formats.
# GLM and the standard library only; no OpenGL, no windowing, no UI.
add_library(posekit_core
  src/math/transform.cpp
  src/math/euler.cpp
  src/joint/joint_type.cpp
  src/joint/joint_motion.cpp
  src/skeleton/skeleton.cpp
  src/skeleton/skeleton_builder.cpp
  src/pose/pose.cpp
  src/pose/mirror.cpp
  src/fk/forward_kinematics.cpp
  src/ik/ik_solver.cpp
  src/ik/two_bone.cpp
  src/animation/curve.cpp
  src/animation/clip.cpp
  src/geometry/ray_box.cpp
  src/geometry/bounds.cpp
)
add_library(posekit::core ALIAS posekit_core)
target_include_directories(posekit_core PUBLIC include PRIVATE src)
target_link_libraries(posekit_core PUBLIC glm::glm PRIVATE posekit_warnings)

# posekit_io: the file formats, on top of core. nlohmann-json and urdfdom (with the TinyXML and
# console_bridge it is built on) stay private to it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom tinyxml console_bridge)
add_library(posekit_io
  src/io/load_error.cpp
  src/io/file.cpp
  src/io/json_support.cpp
  src/io/rig_json.cpp
  src/io/pose_json.cpp
  src/io/anim_json.cpp
  src/io/world_json.cpp
  src/io/file_format.cpp
  src/io/bvh_reader.cpp
  src/io/bvh_writer.cpp
  src/io/interchange.cpp
  src/io/gltf_export.cpp
  src/io/urdf_import.cpp
)
add_library(posekit::io ALIAS posekit_io)
target_include_directories(posekit_io PUBLIC include PRIVATE src)
target_link_libraries(posekit_io PUBLIC posekit_core PRIVATE nlohmann_json::nlohmann_json PkgConfig::URDFDOM posekit_warnings)
