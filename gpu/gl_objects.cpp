#include "gpu/gl_objects.h"

#include <algorithm>
#include <optional>
#include <sstream>

#include "gpu/gl_error.h"
#include "gpu/gl_features.h"
#include "gpu/volume_texture.h"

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

namespace {

bool dsa() { return current_features().direct_state_access; }

// Bind-to-edit: the texture on unit 0 (every draw binds its own textures again).
void bind_for_edit(GLuint tex, GLenum target) {
  PVTC_GL(glActiveTexture(GL_TEXTURE0));
  PVTC_GL(glBindTexture(target, tex));
}

int dimensions(GLenum target) {
  switch (target) {
    case GL_TEXTURE_1D:
    case GL_TEXTURE_BUFFER:
      return 1;
    case GL_TEXTURE_2D:
    case GL_TEXTURE_1D_ARRAY:
      return 2;
    default:
      return 3;
  }
}

bool is_s3tc(GLenum internal_format) { return internal_format >= 0x83F0 && internal_format <= 0x83F3; }

// The 2D ASTC footprint of an internal format, if it is one.
std::optional<Footprint> astc_footprint(GLenum internal_format) {
  for (const Footprint& fp : astc_2d_footprints())
    if (astc_2d_internal_format(fp) == internal_format) return fp;
  return std::nullopt;
}

// Bytes of a DXT1/DXT3 or 2D ASTC image (the compressed formats gpu/ allocates without immutable storage).
size_t compressed_bytes(GLenum internal_format, uint32_t w, uint32_t h, uint32_t d) {
  if (const auto fp = astc_footprint(internal_format))
    return size_t((w + fp->x - 1) / fp->x) * ((h + fp->y - 1) / fp->y) * d * 16;
  const size_t block = internal_format == 0x83F0 /* DXT1 */ || internal_format == 0x83F1 ? 8 : 16;
  return size_t((w + 3) / 4) * ((h + 3) / 4) * d * block;
}

}  // namespace

Texture create_texture(GLenum target) {
  GLuint id = 0;
  if (dsa()) {
    PVTC_GL(glCreateTextures(target, 1, &id));
  } else {
    PVTC_GL(glGenTextures(1, &id));
    bind_for_edit(id, target);  // the first bind makes the object
  }
  return Texture(id);
}

Buffer create_buffer() {
  GLuint id = 0;
  if (dsa()) {
    PVTC_GL(glCreateBuffers(1, &id));
  } else {
    PVTC_GL(glGenBuffers(1, &id));
  }
  return Buffer(id);
}

VertexArray create_vertex_array() {
  GLuint id = 0;
  if (dsa()) {
    PVTC_GL(glCreateVertexArrays(1, &id));
  } else {
    PVTC_GL(glGenVertexArrays(1, &id));
  }
  return VertexArray(id);
}

void texture_storage(GLuint tex, GLenum target, GLenum internal_format, uint32_t w, uint32_t h, uint32_t d) {
  const GLsizei x = GLsizei(w), y = GLsizei(h), z = GLsizei(d);
  const int dims = dimensions(target);
  const GlFeatures& f = current_features();
  if (f.direct_state_access && f.immutable_storage) {
    if (dims == 1)
      PVTC_GL(glTextureStorage1D(tex, 1, internal_format, x));
    else if (dims == 2)
      PVTC_GL(glTextureStorage2D(tex, 1, internal_format, x, y));
    else
      PVTC_GL(glTextureStorage3D(tex, 1, internal_format, x, y, z));
    return;
  }
  bind_for_edit(tex, target);
  if (f.immutable_storage) {
    if (dims == 1)
      PVTC_GL(glTexStorage1D(target, 1, internal_format, x));
    else if (dims == 2)
      PVTC_GL(glTexStorage2D(target, 1, internal_format, x, y));
    else
      PVTC_GL(glTexStorage3D(target, 1, internal_format, x, y, z));
  } else if (is_s3tc(internal_format) || astc_footprint(internal_format)) {
    // Compressed storage without data still needs its size; no unpack buffer may be bound.
    const GLsizei bytes = GLsizei(compressed_bytes(internal_format, w, h, d));
    if (dims == 2)
      PVTC_GL(glCompressedTexImage2D(target, 0, internal_format, x, y, 0, bytes, nullptr));
    else
      PVTC_GL(glCompressedTexImage3D(target, 0, internal_format, x, y, z, 0, bytes, nullptr));
  } else {
    // Any client format/type will do for no data; GL_RED/GL_UNSIGNED_BYTE is valid with every colour format.
    if (dims == 1)
      PVTC_GL(glTexImage1D(target, 0, GLint(internal_format), x, 0, GL_RED, GL_UNSIGNED_BYTE, nullptr));
    else if (dims == 2)
      PVTC_GL(glTexImage2D(target, 0, GLint(internal_format), x, y, 0, GL_RED, GL_UNSIGNED_BYTE, nullptr));
    else
      PVTC_GL(glTexImage3D(target, 0, GLint(internal_format), x, y, z, 0, GL_RED, GL_UNSIGNED_BYTE, nullptr));
  }
  // Mutable storage: say there is one level, or the texture is incomplete for sampling.
  PVTC_GL(glTexParameteri(target, GL_TEXTURE_MAX_LEVEL, 0));
}

void texture_parameter(GLuint tex, GLenum target, GLenum name, GLint value) {
  if (dsa()) {
    PVTC_GL(glTextureParameteri(tex, name, value));
    return;
  }
  bind_for_edit(tex, target);
  PVTC_GL(glTexParameteri(target, name, value));
}

void texture_image(GLuint tex, GLenum target, uint32_t w, uint32_t h, uint32_t d, GLenum format, GLenum type,
                   const void* pixels) {
  const GLsizei x = GLsizei(w), y = GLsizei(h), z = GLsizei(d);
  const int dims = dimensions(target);
  if (dsa()) {
    if (dims == 1)
      PVTC_GL(glTextureSubImage1D(tex, 0, 0, x, format, type, pixels));
    else if (dims == 2)
      PVTC_GL(glTextureSubImage2D(tex, 0, 0, 0, x, y, format, type, pixels));
    else
      PVTC_GL(glTextureSubImage3D(tex, 0, 0, 0, 0, x, y, z, format, type, pixels));
    return;
  }
  bind_for_edit(tex, target);
  if (dims == 1)
    PVTC_GL(glTexSubImage1D(target, 0, 0, x, format, type, pixels));
  else if (dims == 2)
    PVTC_GL(glTexSubImage2D(target, 0, 0, 0, x, y, format, type, pixels));
  else
    PVTC_GL(glTexSubImage3D(target, 0, 0, 0, 0, x, y, z, format, type, pixels));
}

void compressed_texture_image(GLuint tex, GLenum target, uint32_t w, uint32_t h, uint32_t d, GLenum internal_format,
                              size_t bytes, const void* data) {
  const GLsizei x = GLsizei(w), y = GLsizei(h), z = GLsizei(d), n = GLsizei(bytes);
  const int dims = dimensions(target);
  if (dsa()) {
    if (dims == 2)
      PVTC_GL(glCompressedTextureSubImage2D(tex, 0, 0, 0, x, y, internal_format, n, data));
    else
      PVTC_GL(glCompressedTextureSubImage3D(tex, 0, 0, 0, 0, x, y, z, internal_format, n, data));
    return;
  }
  bind_for_edit(tex, target);
  if (dims == 2)
    PVTC_GL(glCompressedTexSubImage2D(target, 0, 0, 0, x, y, internal_format, n, data));
  else
    PVTC_GL(glCompressedTexSubImage3D(target, 0, 0, 0, 0, x, y, z, internal_format, n, data));
}

void read_texture_image(GLuint tex, GLenum target, GLenum format, GLenum type, size_t bytes, void* out) {
  if (dsa()) {
    PVTC_GL(glGetTextureImage(tex, 0, format, type, GLsizei(bytes), out));
    return;
  }
  bind_for_edit(tex, target);
  PVTC_GL(glGetTexImage(target, 0, format, type, out));
}

void read_compressed_texture_image(GLuint tex, GLenum target, size_t bytes, void* out) {
  if (dsa()) {
    PVTC_GL(glGetCompressedTextureImage(tex, 0, GLsizei(bytes), out));
    return;
  }
  bind_for_edit(tex, target);
  PVTC_GL(glGetCompressedTexImage(target, 0, out));
}

GLint texture_level_parameter(GLuint tex, GLenum target, GLenum name) {
  GLint v = 0;
  if (dsa()) {
    PVTC_GL(glGetTextureLevelParameteriv(tex, 0, name, &v));
  } else {
    bind_for_edit(tex, target);
    PVTC_GL(glGetTexLevelParameteriv(target, 0, name, &v));
  }
  return v;
}

void bind_texture_unit(GLuint unit, GLuint tex, GLenum target) {
  if (dsa()) {
    PVTC_GL(glBindTextureUnit(unit, tex));
    return;
  }
  PVTC_GL(glActiveTexture(GL_TEXTURE0 + unit));
  PVTC_GL(glBindTexture(target, tex));
  PVTC_GL(glActiveTexture(GL_TEXTURE0));
}

void bind_sampler_uniform(GLuint program, const char* name, GLint unit) {
  const GLint loc = glGetUniformLocation(program, name);
  if (loc >= 0) PVTC_GL(glUniform1i(loc, unit));
}

void buffer_storage(GLuint buf, size_t bytes, const void* data, bool dynamic) {
  const GlFeatures& f = current_features();
  if (f.direct_state_access && f.buffer_storage) {
    PVTC_GL(glNamedBufferStorage(buf, GLsizeiptr(bytes), data, dynamic ? GL_DYNAMIC_STORAGE_BIT : 0));
    return;
  }
  PVTC_GL(glBindBuffer(GL_COPY_WRITE_BUFFER, buf));
  if (f.buffer_storage) {
    PVTC_GL(glBufferStorage(GL_COPY_WRITE_BUFFER, GLsizeiptr(bytes), data, dynamic ? GL_DYNAMIC_STORAGE_BIT : 0));
  } else {
    PVTC_GL(glBufferData(GL_COPY_WRITE_BUFFER, GLsizeiptr(bytes), data, dynamic ? GL_STREAM_DRAW : GL_STATIC_DRAW));
  }
  PVTC_GL(glBindBuffer(GL_COPY_WRITE_BUFFER, 0));
}

void buffer_sub_data(GLuint buf, size_t offset, size_t bytes, const void* data) {
  if (dsa()) {
    PVTC_GL(glNamedBufferSubData(buf, GLintptr(offset), GLsizeiptr(bytes), data));
    return;
  }
  PVTC_GL(glBindBuffer(GL_COPY_WRITE_BUFFER, buf));
  PVTC_GL(glBufferSubData(GL_COPY_WRITE_BUFFER, GLintptr(offset), GLsizeiptr(bytes), data));
  PVTC_GL(glBindBuffer(GL_COPY_WRITE_BUFFER, 0));
}

Texture buffer_texture_rgba32f(const Buffer& buf) {
  Texture tex = create_texture(GL_TEXTURE_BUFFER);
  if (dsa()) {
    PVTC_GL(glTextureBuffer(tex.get(), GL_RGBA32F, buf.get()));
  } else {
    bind_for_edit(tex.get(), GL_TEXTURE_BUFFER);
    PVTC_GL(glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, buf.get()));
    PVTC_GL(glBindTexture(GL_TEXTURE_BUFFER, 0));
  }
  return tex;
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
  texture_storage(color_.get(), GL_TEXTURE_2D, GL_RGBA8, width, height);
  GLuint id = 0;
  GLenum status = 0;
  if (dsa()) {
    PVTC_GL(glCreateFramebuffers(1, &id));
    fbo_ = Framebuffer(id);
    PVTC_GL(glNamedFramebufferTexture(fbo_.get(), GL_COLOR_ATTACHMENT0, color_.get(), 0));
    status = glCheckNamedFramebufferStatus(fbo_.get(), GL_FRAMEBUFFER);
  } else {
    PVTC_GL(glGenFramebuffers(1, &id));
    fbo_ = Framebuffer(id);
    PVTC_GL(glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get()));
    PVTC_GL(glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.get(), 0));
    status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  }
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
  texture_image(color_.get(), GL_TEXTURE_2D, width_, height_, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
}

std::vector<uint8_t> RenderTarget::read_rgba8() const {
  std::vector<uint8_t> out(size_t(width_) * height_ * 4);
  PVTC_GL(glPixelStorei(GL_PACK_ALIGNMENT, 1));
  read_texture_image(color_.get(), GL_TEXTURE_2D, GL_RGBA, GL_UNSIGNED_BYTE, out.size(), out.data());
  return out;
}

}  // namespace pvtc::gpu
