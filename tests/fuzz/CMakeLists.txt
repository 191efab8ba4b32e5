# libFuzzer targets (POSEKIT_FUZZ=ON, clang). The top CMakeLists instruments every target for
# coverage and ASan + UBSan; the fuzz targets add libFuzzer's main. scripts/fuzz-bvh builds and runs.
add_executable(bvh_fuzz bvh_fuzz.cpp)
target_link_libraries(bvh_fuzz PRIVATE posekit_io posekit_warnings)
target_link_options(bvh_fuzz PRIVATE -fsanitize=fuzzer)
