# posekit_render_gl_tests: the OpenGL image tests, headless, run twice: through EGL ("egl: ...")
# and through OSMesa ("osmesa: ..."), against the same goldens (both are Mesa's llvmpipe here).
# Included from tests/CMakeLists.txt (after doctest.cmake), so CMAKE_CURRENT_SOURCE_DIR is tests/.
#   golden images:   tests/golden/<case>.png, changed only by scripts/update-goldens
#   failure images:  <build>/tests/render_output/<case>.actual.png and <case>.diff.png
if(POSEKIT_BUILD_GL_TESTS)
  file(GLOB POSEKIT_RENDER_GL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*_gl_test.cpp)
  add_executable(posekit_render_gl_tests
    ${CMAKE_CURRENT_SOURCE_DIR}/support/doctest_main.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/support/image_compare.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/render/lsan_off.cpp
    ${POSEKIT_RENDER_GL_TEST_SOURCES})
  target_include_directories(posekit_render_gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(posekit_render_gl_tests PRIVATE
    posekit_offscreen posekit_cli posekit_io doctest::doctest posekit_warnings)
  target_compile_definitions(posekit_render_gl_tests PRIVATE
    POSEKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    POSEKIT_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    POSEKIT_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/render_output")
  # Under the asan preset, LSAN_OPTIONS points at tests/lsan.supp (Mesa's own leaks).
  # doctest.cmake names its generated files after EXTRA_ARGS alone, so the two discoveries differ
  # there in a way that changes nothing (each test runs one case).
  doctest_discover_tests(posekit_render_gl_tests TEST_PREFIX "egl: " EXTRA_ARGS --order-by=file
                         PROPERTIES ENVIRONMENT "POSEKIT_GL=egl" TEST_LIST POSEKIT_RENDER_EGL_TESTS)
  doctest_discover_tests(posekit_render_gl_tests TEST_PREFIX "osmesa: " EXTRA_ARGS --order-by=name
                         PROPERTIES ENVIRONMENT "POSEKIT_GL=osmesa" TEST_LIST POSEKIT_RENDER_OSMESA_TESTS)
endif()

# No binary links OSMesa (or EGL): both are opened at run time, so a machine without OSMesa runs
# everything through EGL.
foreach(binary posekit posekit_render_gl_tests posekit_cli_tests posekit_core_tests)
  add_test(NAME "headless GL: ${binary} has no NEEDED entry for libOSMesa or libEGL"
           COMMAND sh -c "needed=$(readelf -d \"$0\" | grep NEEDED) || exit 1; echo \"$needed\"; ! echo \"$needed\" | grep -Ei 'libOSMesa|libEGL'"
                   $<TARGET_FILE:${binary}>)
endforeach()

# The fallbacks, as a user meets them through posekit render ($1 the rig, $2 the PNG).
set(HUMAN ${PROJECT_SOURCE_DIR}/assets/rigs/human.json)
set(RENDER "\"$0\" render \"$1\" --size 64x64 --verbose --out \"$2\"")
add_test(NAME "headless GL: without OSMesa, posekit render draws through EGL"
         COMMAND sh -c "out=$(POSEKIT_OSMESA_LIBRARY=/nonexistent/libOSMesa.so.8 ${RENDER} 2>&1); code=$?; echo \"$out\"; test $code -eq 0 && test -s \"$2\" && echo \"$out\" | grep -q '^GL EGL: ' && ! echo \"$out\" | grep -q OSMesa"
                 ${POSEKIT_EXE} ${HUMAN} ${CMAKE_CURRENT_BINARY_DIR}/no_osmesa.png)
add_test(NAME "headless GL: without EGL, posekit render falls back to OSMesa with a note"
         COMMAND sh -c "out=$(POSEKIT_EGL_LIBRARY=/nonexistent/libEGL.so.1 ${RENDER} 2>&1); code=$?; echo \"$out\"; test $code -eq 0 && test -s \"$2\" && echo \"$out\" | grep -q '^posekit: EGL: cannot load /nonexistent/libEGL.so.1.*; rendering through OSMesa$' && echo \"$out\" | grep -q '^GL OSMesa: '"
                 ${POSEKIT_EXE} ${HUMAN} ${CMAKE_CURRENT_BINARY_DIR}/no_egl.png)
add_test(NAME "headless GL: with neither, posekit render says why for both and exits 1"
         COMMAND sh -c "out=$(POSEKIT_EGL_LIBRARY=/nonexistent/libEGL.so.1 POSEKIT_OSMESA_LIBRARY=/nonexistent/libOSMesa.so.8 ${RENDER} 2>&1); code=$?; echo \"$out\"; test $code -eq 1 && ! test -e \"$2\" && echo \"$out\" | grep -q 'no headless OpenGL: EGL: cannot load .*; OSMesa: cannot load '"
                 ${POSEKIT_EXE} ${HUMAN} ${CMAKE_CURRENT_BINARY_DIR}/neither.png)
