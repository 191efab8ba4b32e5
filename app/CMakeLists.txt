find_package(OpenGL REQUIRED)
find_package(PkgConfig REQUIRED)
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

# Each part below has its own include root (PART/include/PART/*.hpp) and sees only the parts it
# links, so an include against the layers fails to compile. The picture: docs/architecture.md.

# posekit_scene: what a frame shows, on the CPU (box instances, the orbit camera, colours, PNG
# images). Core only: the session layer and the no-GL tests use it.
add_library(posekit_scene scene/box_instances.cpp scene/camera.cpp scene/ground_grid.cpp scene/gizmo.cpp scene/image.cpp scene/overlay.cpp
  scene/limit_overlay.cpp scene/onion_skin.cpp scene/thumbnail.cpp scene/motion_trail.cpp)
target_include_directories(posekit_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/scene/include)
target_link_libraries(posekit_scene PUBLIC posekit_core PRIVATE posekit_io PkgConfig::STB posekit_warnings)

# posekit_render: scene + OpenGL 3.3 through glad. No GLFW, no OSMesa, no ImGui: the context's
# owner passes its get-proc-address to render::initGl.
add_library(posekit_render
  render/gl_loader.cpp
  render/shader_program.cpp
  render/box_renderer.cpp
  render/offscreen_target.cpp
  render/texture.cpp
  ${SHADER_SOURCE})
add_library(posekit::render ALIAS posekit_render)
target_include_directories(posekit_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/render/include)
target_link_libraries(posekit_render PUBLIC posekit_scene posekit_glad PRIVATE posekit_warnings)

# posekit_offscreen: headless GL contexts for the CLI, the image tests and the benchmarks. EGL
# and OSMesa are opened at run time (dlopen), so no binary needs either to start; EGL's headers
# come from libegl-dev.
find_path(EGL_INCLUDE_DIR EGL/egl.h REQUIRED)
add_library(posekit_offscreen offscreen/gl_context.cpp offscreen/egl_context.cpp offscreen/osmesa_context.cpp
  offscreen/offscreen_renderer.cpp)
target_include_directories(posekit_offscreen PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/offscreen/include
  PRIVATE ${EGL_INCLUDE_DIR})
target_link_libraries(posekit_offscreen PUBLIC posekit_render PRIVATE ${CMAKE_DL_LIBS} posekit_warnings)

# posekit_editor: the session layer (document, undo, playback clock, files, view): no ImGui, no
# GL, no GLFW, tested by unit tests.
add_library(posekit_editor editor/editor.cpp editor/session.cpp editor/view.cpp editor/gizmo.cpp editor/manipulate.cpp editor/modal_transform.cpp editor/ik_drag.cpp editor/app_files.cpp editor/panel_layout.cpp editor/hierarchy_rows.cpp
  editor/lint_document.cpp editor/time_axis.cpp editor/pose_library.cpp editor/motion_trails.cpp
  editor/selection_sets.cpp editor/box_select.cpp)
target_include_directories(posekit_editor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/editor/include)
target_link_libraries(posekit_editor PUBLIC posekit_core posekit_io posekit_scene PRIVATE posekit_warnings)

# posekit_script: `posekit --script` lines, parsed and run against the session layer.
add_library(posekit_script script/script.cpp script/probe.cpp)
target_include_directories(posekit_script PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/script/include)
target_link_libraries(posekit_script PUBLIC posekit_editor PRIVATE posekit_warnings)

# posekit_cli: the headless commands (testable in-process).
add_library(posekit_cli cli/cli.cpp cli/cli_support.cpp cli/render_command.cpp cli/interchange_commands.cpp
  cli/ik_command.cpp cli/euler_commands.cpp cli/thumbnails_command.cpp)
target_include_directories(posekit_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cli/include)
target_link_libraries(posekit_cli PUBLIC posekit_io PRIVATE posekit_scene posekit_offscreen posekit_warnings)
target_compile_definitions(posekit_cli PRIVATE
  POSEKIT_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
  POSEKIT_VERSION="${PROJECT_VERSION}")

# Dear ImGui with its GLFW and OpenGL3 backends, from Debian's libimgui-dev (pkg-config imgui,
# which brings Debian's stb along).
find_package(glfw3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# posekit_platform: the desktop window (GLFW, a GL 3.3 context, ImGui's backends).
add_library(posekit_platform platform/glfw_window.cpp)
target_include_directories(posekit_platform PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/platform/include)
target_link_libraries(posekit_platform PUBLIC posekit_scene PRIVATE posekit_render PkgConfig::IMGUI glfw OpenGL::GL
  ${CMAKE_DL_LIBS} posekit_warnings)

# posekit_ui: the panels, drawn with ImGui from the session layer's state. No GL calls, no window:
# the top layer hands it what it draws into. GLFW's header only for key codes (ImGui 1.86 indexes
# keys by the backend's codes).
add_library(posekit_ui
  ui/breakdown_panel.cpp
  ui/dialogs.cpp
  ui/dof_slider.cpp
  ui/motion_trails_ui.cpp
  ui/file_dialog.cpp
  ui/fk_inspector.cpp
  ui/hierarchy_panel.cpp
  ui/ik_input.cpp
  ui/joint_panel.cpp
  ui/lint_dialog.cpp
  ui/main_menu.cpp
  ui/onion_skin_menu.cpp
  ui/modal_input.cpp
  ui/selection_sets_panel.cpp
  ui/pose_panel.cpp
  ui/pose_library_panel.cpp
  ui/splitters.cpp
  ui/status_bar.cpp
  ui/curve_view.cpp
  ui/dope_sheet.cpp
  ui/timeline_panel.cpp
  ui/ui.cpp
  ui/viewport.cpp)
target_include_directories(posekit_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/ui/include)
target_link_libraries(posekit_ui PUBLIC posekit_editor PRIVATE PkgConfig::IMGUI posekit_warnings)

# The top layer: main.cpp (the command line or the window) and the App that runs the frame loop.
add_executable(posekit main.cpp app.cpp window_thumbnails.cpp)
target_link_libraries(posekit PRIVATE posekit_ui posekit_script posekit_platform posekit_render posekit_cli
  posekit_editor posekit_warnings)
