#include "render/GlProgram.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstdio>

namespace btv {

namespace {
Result<GLuint> compile(const ShaderStage &stage) {
  const std::string src = "#version 430 core\n" + stage.source;
  GLuint sh = glCreateShader(stage.type);
  const char *p = src.c_str();
  glShaderSource(sh, 1, &p, nullptr);
  glCompileShader(sh);
  GLint ok = 0;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  if (ok == GL_FALSE) {
    GLint len = 0;
    glGetShaderiv(sh, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<std::size_t>(std::max(len, 1)), '\0');
    glGetShaderInfoLog(sh, len, nullptr, log.data());
    glDeleteShader(sh);
    return makeError("shader " + stage.name + " does not compile:\n" + log);
  }
  return sh;
}
} // namespace

Result<unsigned> linkProgram(const std::vector<ShaderStage> &stages, const char *feedbackVarying) {
  GLuint prog = glCreateProgram();
  std::vector<GLuint> shaders;
  for (const ShaderStage &stage : stages) {
    auto sh = compile(stage);
    if (!sh) {
      for (GLuint s : shaders)
        glDeleteShader(s);
      glDeleteProgram(prog);
      return sh.error();
    }
    glAttachShader(prog, sh.value());
    shaders.push_back(sh.value());
  }
  if (feedbackVarying != nullptr)
    glTransformFeedbackVaryings(prog, 1, &feedbackVarying, GL_INTERLEAVED_ATTRIBS);
  glLinkProgram(prog);
  for (GLuint s : shaders)
    glDeleteShader(s);
  GLint ok = 0;
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  if (ok == GL_FALSE) {
    GLint len = 0;
    glGetProgramiv(prog, GL_INFO_LOG_LENGTH, &len);
    std::string log(static_cast<std::size_t>(std::max(len, 1)), '\0');
    glGetProgramInfoLog(prog, len, nullptr, log.data());
    glDeleteProgram(prog);
    return makeError("shader program " + stages.front().name + " does not link:\n" + log);
  }
  return prog;
}

Status glStatus(const std::string &where) {
  GLenum e = glGetError();
  if (e == GL_NO_ERROR)
    return Ok{};
  std::string codes;
  for (; e != GL_NO_ERROR; e = glGetError()) {
    char b[16];
    std::snprintf(b, sizeof b, " 0x%04x", e);
    codes += b;
  }
  return makeError("OpenGL error during " + where + ":" + codes);
}

} // namespace btv
