#include "gpu/gl_objects.h"

#include <algorithm>
#include <sstream>

#include "gpu/gl_error.h"

namespace pvtc::gpu {
namespace {

std::string numbered(const std::string& source) {
  std::istringstream in(source);
  std::ostringstream out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) out << n << ": " << line << "\n";
  return out.str();
}

GLuint compile(GLenum stage, const std::string& source) {
  const GLuint s = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(s, 1, &text, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &len);
    std::string log(size_t(std::max(len, 1)), '\0');
    glGetShaderInfoLog(s, len, nullptr, log.data());
    glDeleteShader(s);
    throw GlError(std::string(stage == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader does not compile:\n" +
                  log.c_str() + "\n" + numbered(source));
  }
  return s;
}

}  // namespace

Texture create_texture(GLenum target) {
  GLuint id = 0;
  PVTC_GL(glCreateTextures(target, 1, &id));
  return Texture(id);
}

Buffer create_buffer() {
  GLuint id = 0;
  PVTC_GL(glCreateBuffers(1, &id));
  return Buffer(id);
}

Program build_program(const std::string& vertex_source, const std::string& fragment_source) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source);
  GLuint fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragment_source);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  Program p(glCreateProgram());
  glAttachShader(p.get(), vs);
  glAttachShader(p.get(), fs);
  glLinkProgram(p.get());
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(p.get(), GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(p.get(), GL_INFO_LOG_LENGTH, &len);
    std::string log(size_t(std::max(len, 1)), '\0');
    glGetProgramInfoLog(p.get(), len, nullptr, log.data());
    throw GlError("program does not link:\n" + std::string(log.c_str()) + "\n" + numbered(fragment_source));
  }
  return p;
}

RenderTarget::RenderTarget(uint32_t width, uint32_t height)
    : width_(width), height_(height), color_(create_texture(GL_TEXTURE_2D)) {
  PVTC_GL(glTextureStorage2D(color_.get(), 1, GL_RGBA8, GLsizei(width), GLsizei(height)));
  GLuint id = 0;
  PVTC_GL(glCreateFramebuffers(1, &id));
  fbo_ = Framebuffer(id);
  PVTC_GL(glNamedFramebufferTexture(fbo_.get(), GL_COLOR_ATTACHMENT0, color_.get(), 0));
  const GLenum status = glCheckNamedFramebufferStatus(fbo_.get(), GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw GlError("RGBA8 framebuffer " + std::to_string(width) + "x" + std::to_string(height) +
                  " is incomplete: " + gl_enum_name(status));
  bind();
}

void RenderTarget::bind() const {
  PVTC_GL(glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get()));
  PVTC_GL(glViewport(0, 0, GLsizei(width_), GLsizei(height_)));
}

void RenderTarget::upload(const std::vector<uint8_t>& rgba) const {
  if (rgba.size() != size_t(width_) * height_ * 4) throw GlError("RenderTarget::upload: size mismatch");
  PVTC_GL(glPixelStorei(GL_UNPACK_ALIGNMENT, 1));
  PVTC_GL(glTextureSubImage2D(color_.get(), 0, 0, 0, GLsizei(width_), GLsizei(height_), GL_RGBA, GL_UNSIGNED_BYTE,
                              rgba.data()));
}

std::vector<uint8_t> RenderTarget::read_rgba8() const {
  std::vector<uint8_t> out(size_t(width_) * height_ * 4);
  PVTC_GL(glPixelStorei(GL_PACK_ALIGNMENT, 1));
  PVTC_GL(glGetTextureImage(color_.get(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(out.size()), out.data()));
  return out;
}

}  // namespace pvtc::gpu
