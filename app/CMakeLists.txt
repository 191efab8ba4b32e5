find_package(OpenGL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_program(GLAD_EXECUTABLE glad REQUIRED)

# The OpenGL 3.3 core loader, generated at build time from the Khronos XML Debian ships
# (python3-glad, --reproducible: nothing is fetched).
set(GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --api gl:core=3.3 --out-path ${GLAD_DIR} --reproducible --quiet c
  COMMENT "Generating the OpenGL 3.3 core loader with glad"
  VERBATIM)
add_library(posekit_glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(posekit_glad PUBLIC ${GLAD_DIR}/include)
target_link_libraries(posekit_glad PUBLIC ${CMAKE_DL_LIBS})

# Shaders become strings in the binary, so nothing depends on the working directory.
file(GLOB POSEKIT_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)
set(SHADER_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
add_custom_command(
  OUTPUT ${SHADER_SOURCE}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${SHADER_SOURCE} "-DSHADERS=${POSEKIT_SHADERS}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${POSEKIT_SHADERS} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

# posekit_render: core + OpenGL only. No GLFW, no OSMesa, no ImGui: the context's owner passes
# its get-proc-address to render::initGl.
add_library(posekit_render
  render/gl_loader.cpp
  render/shader_program.cpp
  render/box_renderer.cpp
  render/box_instances.cpp
  render/camera.cpp
  render/image.cpp
  render/offscreen_target.cpp
  ${SHADER_SOURCE})
add_library(posekit::render ALIAS posekit_render)
target_include_directories(posekit_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(posekit_render PUBLIC posekit_core posekit_glad PRIVATE posekit_io PkgConfig::STB posekit_warnings)

# Headless contexts for the CLI, the image tests and the benchmarks.
add_library(posekit_offscreen platform/osmesa_context.cpp platform/offscreen_renderer.cpp)
target_include_directories(posekit_offscreen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(posekit_offscreen PUBLIC posekit_render PRIVATE PkgConfig::OSMESA posekit_warnings)

# The posekit command-line library (testable in-process) and the posekit executable.
add_library(posekit_cli cli/cli.cpp cli/cli_support.cpp cli/render_command.cpp cli/interchange_commands.cpp cli/ik_command.cpp)
target_include_directories(posekit_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(posekit_cli PUBLIC posekit_io PRIVATE posekit_offscreen posekit_warnings)
target_compile_definitions(posekit_cli PRIVATE
  POSEKIT_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
  POSEKIT_VERSION="${PROJECT_VERSION}")


# The editor's state and commands: no ImGui, no GLFW, tested by unit tests.
add_library(posekit_editor editor/editor.cpp editor/app_files.cpp)
target_include_directories(posekit_editor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(posekit_editor PUBLIC posekit_core posekit_io PRIVATE posekit_warnings)

# Dear ImGui with its GLFW and OpenGL3 backends, from Debian's libimgui-dev (pkg-config imgui,
# which brings Debian's stb along).
find_package(glfw3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(posekit_imgui INTERFACE)
target_link_libraries(posekit_imgui INTERFACE PkgConfig::IMGUI glfw OpenGL::GL ${CMAKE_DL_LIBS})

# The window, its panels and the script runner.
add_library(posekit_app
  platform/glfw_window.cpp
  ui/app.cpp
  ui/app_commands.cpp
  ui/dialogs.cpp
  ui/dof_slider.cpp
  ui/file_dialog.cpp
  ui/hierarchy_panel.cpp
  ui/joint_panel.cpp
  ui/main_menu.cpp
  ui/pose_panel.cpp
  ui/status_bar.cpp
  ui/timeline_panel.cpp
  ui/viewport.cpp
  script/script.cpp)
target_include_directories(posekit_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(posekit_app PUBLIC posekit_editor posekit_render posekit_cli PRIVATE posekit_imgui posekit_warnings)

add_executable(posekit main.cpp)
target_link_libraries(posekit PRIVATE posekit_app posekit_cli posekit_warnings)
