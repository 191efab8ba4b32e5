find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Every test that needs no GL context, no window and no ImGui: core, io, the session layer, the
# script parser and the CPU side of the scene. The layering test below checks that it links
# none of them.
file(GLOB POSEKIT_CORE_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/core/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/app/*_test.cpp)
add_executable(posekit_core_tests support/doctest_main.cpp ${POSEKIT_CORE_TEST_SOURCES})
# ui/key_presses.hpp is plain data (no ImGui, no GLFW): its include root alone, linking nothing.
# core/src for the tests of core's private helpers (math/batch_trig.hpp).
target_include_directories(posekit_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/app/ui/include
                           ${PROJECT_SOURCE_DIR}/core/src)
target_link_libraries(posekit_core_tests PRIVATE posekit_io posekit_editor posekit_script posekit_scene
  nlohmann_json::nlohmann_json doctest::doctest posekit_warnings)
target_compile_definitions(posekit_core_tests PRIVATE
  POSEKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  POSEKIT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Assimp, an independent reader of our glTF and BVH exports (tests/io/assimp_gltf_test.cpp,
# assimp_bvh_test.cpp); tinygltf, the other glTF reader, is header-only and needs nothing here.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ASSIMP REQUIRED IMPORTED_TARGET assimp)
target_link_libraries(posekit_core_tests PRIVATE PkgConfig::ASSIMP)
doctest_discover_tests(posekit_core_tests)
add_test(NAME "layering: posekit_core_tests links no GL, GLFW, ImGui or OSMesa"
         COMMAND sh -c "needed=$(readelf -d \"$0\" | grep NEEDED); echo \"$needed\"; echo \"$needed\" | grep -q libstdc || exit 1; ! echo \"$needed\" | grep -Ei 'lib(GL|OpenGL|GLX|EGL|glfw|imgui|OSMesa)[.-]'"
                 $<TARGET_FILE:posekit_core_tests>)

# The command line, in-process (`posekit render` draws through OSMesa).
file(GLOB POSEKIT_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
add_executable(posekit_cli_tests support/doctest_main.cpp ${POSEKIT_CLI_TEST_SOURCES})
target_include_directories(posekit_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(posekit_cli_tests PRIVATE posekit_cli posekit_io posekit_scene nlohmann_json::nlohmann_json
  doctest::doctest posekit_warnings)
target_compile_definitions(posekit_cli_tests PRIVATE
  POSEKIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  POSEKIT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
doctest_discover_tests(posekit_cli_tests)

# glTF exports of the bundled assets through Khronos's validator (npm gltf-validator, pinned in
# tools/gltf-validator/package-lock.json; scripts/setup runs `npm ci` there). Zero errors and zero
# warnings pass. Without node or its node_modules these tests fail, never skip.
find_program(POSEKIT_NODE node)
if(NOT POSEKIT_NODE)
  message(WARNING "node not found: the gltf_validator tests will fail (apt-get install nodejs npm)")
  set(POSEKIT_NODE node)
endif()
set(GLTF_OUT ${CMAKE_CURRENT_BINARY_DIR}/gltf_out)
file(MAKE_DIRECTORY ${GLTF_OUT})
set(GLTF_VALIDATE ${CMAKE_CURRENT_SOURCE_DIR}/tools/gltf-validator/validate.mjs)
function(posekit_gltf_validator_test name out)
  # ARGN: the rig, then `posekit export` options (--pose, --anim).
  add_test(NAME "gltf_validator: ${name}"
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tools/gltf_export_validate.sh $<TARGET_FILE:posekit>
                   ${POSEKIT_NODE} ${GLTF_VALIDATE} ${GLTF_OUT}/${out} export ${ARGN})
endfunction()
set(ASSETS ${PROJECT_SOURCE_DIR}/assets)
posekit_gltf_validator_test("human + walk-contact as .gltf" human_walk-contact.gltf
  ${ASSETS}/rigs/human.json --pose ${ASSETS}/poses/walk-contact.json)
posekit_gltf_validator_test("human + walk-contact as .glb" human_walk-contact.glb
  ${ASSETS}/rigs/human.json --pose ${ASSETS}/poses/walk-contact.json)
posekit_gltf_validator_test("human + wave animation as .glb" human_wave.glb
  ${ASSETS}/rigs/human.json --anim ${ASSETS}/anims/wave.json)
posekit_gltf_validator_test("human + wave animation as .gltf" human_wave.gltf
  ${ASSETS}/rigs/human.json --anim ${ASSETS}/anims/wave.json)
posekit_gltf_validator_test("robot_arm as .gltf" robot_arm.gltf ${ASSETS}/rigs/robot_arm.json)
posekit_gltf_validator_test("robot_arm as .glb" robot_arm.glb ${ASSETS}/rigs/robot_arm.json)

# docs/batch.md's GNU parallel block, run as written on the real clips: one valid GLB per clip,
# each identical to the one a run on its own writes.
add_test(NAME "batch: docs/batch.md converts the real BVH clips to GLB with GNU parallel"
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tools/batch_parallel_test.sh $<TARGET_FILE:posekit> ${POSEKIT_NODE}
                 ${GLTF_VALIDATE} ${CMAKE_CURRENT_SOURCE_DIR}/data/real/bvh ${CMAKE_CURRENT_BINARY_DIR}/batch_parallel)

# The command as a user runs it: the bundled files validate, a broken one is refused with exit 1.
set(POSEKIT_EXE $<TARGET_FILE:posekit>)
foreach(asset rigs/human.json rigs/robot_arm.json poses/t-pose.json poses/a-pose.json
              poses/walk-contact.json poses/sitting.json poses/reaching.json)
  add_test(NAME "smoke: validate assets/${asset}" COMMAND ${POSEKIT_EXE} validate ${PROJECT_SOURCE_DIR}/assets/${asset})
  set_tests_properties("smoke: validate assets/${asset}" PROPERTIES PASS_REGULAR_EXPRESSION "^ok: ")
endforeach()

add_test(NAME "smoke: validate refuses tests/data/truncated.json with exit 1"
         COMMAND sh -c "\"$0\" validate \"$1\"; test $? -eq 1" ${POSEKIT_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/data/truncated.json)
set_tests_properties("smoke: validate refuses tests/data/truncated.json with exit 1" PROPERTIES
  PASS_REGULAR_EXPRESSION "truncated.json:[0-9]+:[0-9]+: invalid JSON")

# posekit fk against an independent FK written in Python (double precision, quaternions,
# recursion): the bundled rigs and poses to 1e-5, and random rigs of up to 40 joints to 1e-4.
set(FK_CHECK ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/fk_check.py --posekit ${POSEKIT_EXE})
add_test(NAME "fk_check: reference self-test" COMMAND ${FK_CHECK} --self-test)
add_test(NAME "fk_check: bundled rigs and poses" COMMAND ${FK_CHECK}
  --rig ${PROJECT_SOURCE_DIR}/assets/rigs/human.json
  --rig ${PROJECT_SOURCE_DIR}/assets/rigs/human.json --pose ${PROJECT_SOURCE_DIR}/assets/poses/a-pose.json
  --rig ${PROJECT_SOURCE_DIR}/assets/rigs/human.json --pose ${PROJECT_SOURCE_DIR}/assets/poses/walk-contact.json
  --rig ${PROJECT_SOURCE_DIR}/assets/rigs/human.json --pose ${PROJECT_SOURCE_DIR}/assets/poses/sitting.json
  --rig ${PROJECT_SOURCE_DIR}/assets/rigs/human.json --pose ${PROJECT_SOURCE_DIR}/assets/poses/reaching.json
  --rig ${PROJECT_SOURCE_DIR}/assets/rigs/robot_arm.json
  --tol 1e-5)
add_test(NAME "fk_check: 200 random rigs" COMMAND ${FK_CHECK} --random 200 --seed 7 --random-tol 1e-4)

# posekit import refuses each broken BVH in tests/data/bvh with exit 1, naming the file, line and column.
# Both are checked in the shell: a PASS_REGULAR_EXPRESSION would make CTest ignore the exit code.
foreach(case "truncated.bvh;11:1" "short_row.bvh;19:12" "nan.bvh;20:7" "bad_keyword.bvh;8:3" "frames_lie.bvh;20:16")
  list(GET case 0 file)
  list(GET case 1 where)  # line:column
  add_test(NAME "smoke: import refuses tests/data/bvh/${file} with exit 1"
           COMMAND sh -c "out=$(\"$0\" import \"$1\" --rig-out \"$2\" 2>&1); code=$?; echo \"$out\"; test $code -eq 1 && echo \"$out\" | grep -qF -- \"$3\""
                   ${POSEKIT_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/data/bvh/${file} ${CMAKE_CURRENT_BINARY_DIR}/refused_${file}.json
                   "${file}:${where}: ")
endforeach()

# The same for broken URDF files, and the real robots and our own import with exit 0 into rigs
# that validate.
foreach(case "truncated.urdf;6" "planar.urdf;5" "nan_origin.urdf;8")
  list(GET case 0 file)
  list(GET case 1 line)
  add_test(NAME "smoke: import refuses tests/data/urdf/${file} with exit 1"
           COMMAND sh -c "out=$(\"$0\" import \"$1\" --rig-out \"$2\" 2>&1); code=$?; echo \"$out\"; test $code -eq 1 && echo \"$out\" | grep -qF -- \"$3\""
                   ${POSEKIT_EXE} ${CMAKE_CURRENT_SOURCE_DIR}/data/urdf/${file} ${CMAKE_CURRENT_BINARY_DIR}/refused_${file}.json
                   "${file}:${line}")
endforeach()
foreach(robot ${CMAKE_CURRENT_SOURCE_DIR}/data/real/urdf/ur5_robot.urdf ${CMAKE_CURRENT_SOURCE_DIR}/data/real/urdf/panda.urdf
              ${CMAKE_CURRENT_SOURCE_DIR}/data/real/urdf/r2d2_flexible.urdf ${PROJECT_SOURCE_DIR}/assets/robots/pk_arm.urdf)
  get_filename_component(name ${robot} NAME_WE)
  add_test(NAME "smoke: import ${name}.urdf writes a rig that validates"
           COMMAND sh -c "\"$0\" import \"$1\" --rig-out \"$2\" && \"$0\" validate \"$2\""
                   ${POSEKIT_EXE} ${robot} ${CMAKE_CURRENT_BINARY_DIR}/imported_${name}.json)
  set_tests_properties("smoke: import ${name}.urdf writes a rig that validates" PROPERTIES PASS_REGULAR_EXPRESSION "ok: [0-9]+ joints")
endforeach()

# posekit import + export of the real clips against an independent BVH reading in Python (double
# precision, its own parser), every joint in every frame to 1e-5 of the clip's size. The clips are
# listed, not globbed, so a missing one fails its test instead of vanishing from the list.
set(BVH_CHECK ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/bvh_check.py --posekit ${POSEKIT_EXE})
add_test(NAME "bvh_check: reference self-test" COMMAND ${BVH_CHECK} --self-test)
foreach(clip cmu_12_03.bvh cmu_02_02_dazfriendly.bvh makehuman_walk1.bvh)
  add_test(NAME "bvh_check: tests/data/real/bvh/${clip}" COMMAND ${BVH_CHECK} --tol 1e-5 ${CMAKE_CURRENT_SOURCE_DIR}/data/real/bvh/${clip})
endforeach()
include(${CMAKE_CURRENT_SOURCE_DIR}/render/render_tests.cmake)

# The real window under Xvfb, driven by --script, checked against the OSMesa render of the same
# pose (ID passes). Exit 77 (no Xvfb here) is a skip, with the reason printed.
if(POSEKIT_BUILD_APP)
  add_test(NAME "e2e: scripted window pose matches the offscreen render"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/e2e_test.py ${POSEKIT_EXE}
                   ${PROJECT_SOURCE_DIR}/assets/rigs/human.json)
  set_tests_properties("e2e: scripted window pose matches the offscreen render" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
  # Randomize in the window against posekit randomize; ignore limits, the gimbal meters and the
  # out-of-limits highlight in a screenshot of the panels.
  add_test(NAME "e2e: pose aids (randomize, ignore limits, gimbal meters)"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/e2e_pose_aids_test.py ${POSEKIT_EXE}
                   ${PROJECT_SOURCE_DIR}/assets/rigs/human.json)
  set_tests_properties("e2e: pose aids (randomize, ignore limits, gimbal meters)" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # The onion skin: O in the window shows warm and cool ghosts around the moving arm, never picked.
  add_test(NAME "e2e: onion skin (O shows ghosts around the moving arm, never picked)"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/e2e_ghosts_test.py ${POSEKIT_EXE}
                   ${PROJECT_SOURCE_DIR}/assets/rigs/human.json ${PROJECT_SOURCE_DIR}/assets/anims/wave.json)
  set_tests_properties("e2e: onion skin (O shows ghosts around the moving arm, never picked)" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # The joint panel's breakdown slider under the real mouse: a press, an overshooting drag (live),
  # auto-key at the playhead, one ctrl+z, and Esc during a drag.
  add_test(NAME "e2e: breakdown slider (overshoot, auto-key, undo, Esc)"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/e2e_breakdown_test.py ${POSEKIT_EXE}
                   ${PROJECT_SOURCE_DIR}/assets/rigs/human.json)
  set_tests_properties("e2e: breakdown slider (overshoot, auto-key, undo, Esc)" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # Motion trails: M turns them on, a click on a key dot moves the playhead (xdotool under Xvfb).
  add_test(NAME "e2e: motion trails (M, a click on a key dot jumps the playhead)"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/e2e_trails_test.py ${POSEKIT_EXE}
                   ${PROJECT_SOURCE_DIR}/assets/rigs/human.json)
  set_tests_properties("e2e: motion trails (M, a click on a key dot jumps the playhead)" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # Multi-select with real input (xdotool): ctrl+click in the viewport, B + drag box select, K keys all.
  add_test(NAME "e2e-multiselect: ctrl+click toggles, a box selects the joints inside it, K keys them all"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/e2e_multiselect_test.py ${POSEKIT_EXE}
                   ${PROJECT_SOURCE_DIR}/assets/rigs/human.json)
  set_tests_properties("e2e-multiselect: ctrl+click toggles, a box selects the joints inside it, K keys them all"
                       PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # Real mouse and keyboard input (xdotool) on the window, each case on its own Xvfb. The IK
  # and pin cases skip until the window has IK drags and pins (the script's `pin` line).
  foreach(case_and_name
      "ring-rz|dragging a ring changes only its DOF (upper_arm_l.rz), by a plausible amount and sign"
      "ring-ry|dragging a ring changes only its DOF (upper_arm_l.ry), by a plausible amount and sign"
      "undo|ctrl+z after a ring drag restores the pose exactly"
      "escape|Esc during a ring drag restores the values"
      "ik|ctrl-dragging the hand brings it to the dragged point within a pixel's worth"
      "pin|a pinned foot stays put while the hips are ctrl-dragged"
      "taps|instant key taps (ctrl+z, K, I, R X 30 Enter) are none of them missed"
      "resize|dragging the hierarchy splitter moves the 3D view by as much, a double-click restores it, the size is saved"
      "follow|shift+F keeps the walking root in place on screen, shift+Home frames the whole walk"
      "align|ruler, dope sheet and curve view put a frame at the same x, also after zoom, pan, Home and a followed jump, and a ruler click moves the playhead there"
      "curves|a box selects keys across curves, a drag moves them together and Delete removes them, each one undo step")
    string(REPLACE "|" ";" parts "${case_and_name}")
    list(GET parts 0 case)
    list(GET parts 1 name)
    add_test(NAME "e2e-mouse: ${name}"
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/e2e_mouse_test.py ${POSEKIT_EXE}
                     ${PROJECT_SOURCE_DIR}/assets/rigs/human.json ${case})
    set_tests_properties("e2e-mouse: ${name}" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  endforeach()
  # The Poses panel: thumbnails made in the window, a real click on one applies its pose.
  add_test(NAME "e2e: pose library (a click on a thumbnail applies the pose)"
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/app/e2e_pose_library_test.py ${POSEKIT_EXE}
                   ${PROJECT_SOURCE_DIR}/assets/rigs/human.json ${PROJECT_SOURCE_DIR}/assets/poses)
  set_tests_properties("e2e: pose library (a click on a thumbnail applies the pose)" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
endif()
