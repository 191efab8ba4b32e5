# Turns shader files into a C++ source with one string per file, so the program never reads
# shaders from the working directory. Run as:
#   cmake -DOUTPUT=shaders.cpp -DSHADERS="a.vert;b.frag" -P embed_shaders.cmake
set(content "// Generated from shaders/ by cmake/embed_shaders.cmake. Do not edit.\n")
string(APPEND content "#include \"render/shader_sources.hpp\"\n\nnamespace posekit::render::shaders {\n\n")
set(table "")
foreach(path IN LISTS SHADERS)
  get_filename_component(name "${path}" NAME)
  string(MAKE_C_IDENTIFIER "${name}" id)
  file(READ "${path}" text)
  string(APPEND content "static const char ${id}[] = R\"posekit_glsl(${text})posekit_glsl\";\n")
  string(APPEND table "    {\"${name}\", ${id}},\n")
endforeach()
string(APPEND content "\nstd::span<const ShaderSource> all() {\n  static const ShaderSource kAll[] = {\n${table}  };\n  return kAll;\n}\n\n}  // namespace posekit::render::shaders\n")
file(WRITE "${OUTPUT}.tmp" "${content}")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
