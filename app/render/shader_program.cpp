#include "render/shader_program.hpp"

#include <regex>
#include <stdexcept>
#include <string>

#include <glad/gl.h>

#include "render/shader_sources.hpp"

namespace posekit::render {
namespace {

std::string_view sourceNamed(std::string_view name) {
  for (const shaders::ShaderSource& s : shaders::all()) {
    if (s.name == name) return s.text;
  }
  throw std::runtime_error("no embedded shader named " + std::string(name));
}

unsigned compile(GLenum stage, std::string_view name) {
  const std::string_view text = sourceNamed(name);
  const GLuint shader = glCreateShader(stage);
  const GLchar* data = text.data();
  const GLint length = static_cast<GLint>(text.size());
  glShaderSource(shader, 1, &data, &length);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint size = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &size);
    std::string log(static_cast<std::size_t>(std::max(size, 1)), '\0');
    glGetShaderInfoLog(shader, size, nullptr, log.data());
    glDeleteShader(shader);
    throw std::runtime_error(annotateShaderLog(log.c_str(), name));
  }
  return shader;
}

}  // namespace

std::string annotateShaderLog(std::string_view log, std::string_view fileName) {
  static const std::regex mesa(R"(^\s*\d+:(\d+)\((\d+)\):\s*)");  // 0:12(3): error: ...
  static const std::regex other(R"(^\s*\d+\((\d+)\)\s*:\s*)");    // 0(12) : error ...
  std::string out;
  std::size_t start = 0;
  while (start < log.size()) {
    std::size_t end = log.find('\n', start);
    if (end == std::string_view::npos) end = log.size();
    const std::string line(log.substr(start, end - start));
    std::smatch m;
    if (std::regex_search(line, m, mesa)) {
      out += std::string(fileName) + ":" + m[1].str() + ":" + m[2].str() + ": " + m.suffix().str();
    } else if (std::regex_search(line, m, other)) {
      out += std::string(fileName) + ":" + m[1].str() + ": " + m.suffix().str();
    } else if (!line.empty()) {
      out += std::string(fileName) + ": " + line;
    }
    if (!line.empty()) out += '\n';
    start = end + 1;
  }
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

ShaderProgram::ShaderProgram(std::string_view vertexName, std::string_view fragmentName) {
  const unsigned vertex = compile(GL_VERTEX_SHADER, vertexName);
  unsigned fragment = 0;
  try {
    fragment = compile(GL_FRAGMENT_SHADER, fragmentName);
  } catch (...) {
    glDeleteShader(vertex);
    throw;
  }
  program_ = glCreateProgram();
  glAttachShader(program_, vertex);
  glAttachShader(program_, fragment);
  glLinkProgram(program_);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint size = 0;
    glGetProgramiv(program_, GL_INFO_LOG_LENGTH, &size);
    std::string log(static_cast<std::size_t>(std::max(size, 1)), '\0');
    glGetProgramInfoLog(program_, size, nullptr, log.data());
    glDeleteProgram(program_);
    program_ = 0;
    throw std::runtime_error(std::string(vertexName) + " + " + std::string(fragmentName) + ": link error: " + log.c_str());
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_ != 0) glDeleteProgram(program_);
}

int ShaderProgram::uniform(const char* name) const { return glGetUniformLocation(program_, name); }

}  // namespace posekit::render
