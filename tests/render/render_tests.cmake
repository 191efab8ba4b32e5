# posekit_render_gl_tests: the OpenGL image tests, headless through OSMesa (Mesa's llvmpipe).
# Included from tests/CMakeLists.txt (after doctest.cmake), so CMAKE_CURRENT_SOURCE_DIR is tests/.
#   golden images:   tests/golden/<case>.png, changed only by scripts/update-goldens
#   failure images:  <build>/tests/render_output/<case>.actual.png and <case>.diff.png
if(POSEKIT_BUILD_GL_TESTS)
  file(GLOB POSEKIT_RENDER_GL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*_gl_test.cpp)
  add_executable(posekit_render_gl_tests
    ${CMAKE_CURRENT_SOURCE_DIR}/support/doctest_main.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/support/image_compare.cpp
    ${POSEKIT_RENDER_GL_TEST_SOURCES})
  target_include_directories(posekit_render_gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(posekit_render_gl_tests PRIVATE
    posekit_offscreen posekit_cli posekit_io doctest::doctest posekit_warnings)
  target_compile_definitions(posekit_render_gl_tests PRIVATE
    POSEKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    POSEKIT_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    POSEKIT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/render_output")
  # Under the asan preset, LSAN_OPTIONS points at tests/lsan.supp (OSMesa's own leaks).
  doctest_discover_tests(posekit_render_gl_tests)
endif()
