#pragma once
// A linked GLSL program built from embedded sources. Compile and link errors throw
// std::runtime_error with the shader file and line: "box.frag:12:3: error: ...".

#include <string>
#include <string_view>

namespace posekit::render {

class ShaderProgram {
 public:
  ShaderProgram(std::string_view vertexName, std::string_view fragmentName);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  unsigned id() const { return program_; }
  int uniform(const char* name) const;  // location, or -1 when the linker dropped it

 private:
  unsigned program_ = 0;
};

// Rewrites a GLSL info log's "0:12(3): error" (Mesa) or "0(12) : error" (others) lines into
// "box.frag:12:3: error", so messages point at the file in shaders/.
std::string annotateShaderLog(std::string_view log, std::string_view fileName);

}  // namespace posekit::render
