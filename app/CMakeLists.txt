# The posekit command-line library (testable in-process) and the posekit executable.
add_library(posekit_cli cli/cli.cpp)
target_include_directories(posekit_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(posekit_cli PUBLIC posekit_io PRIVATE posekit_warnings)
target_compile_definitions(posekit_cli PRIVATE
  POSEKIT_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
  POSEKIT_VERSION="${PROJECT_VERSION}")

add_executable(posekit main.cpp)
target_link_libraries(posekit PRIVATE posekit_cli posekit_warnings)
