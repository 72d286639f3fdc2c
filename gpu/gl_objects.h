// Owning handles for GL objects (moved, never copied), and the small helpers every GL user of gpu/
// needs: an RGBA8 render target, a program built from sources with its log in the error, and the texture
// and buffer calls of the one code path, which use direct state access and immutable storage where the
// current context offers them (gpu/gl_features.h) and bind-to-edit on texture unit 0 otherwise.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "gpu/gl.h"

namespace pvtc::gpu {

template <void (*Delete)(GLuint)>
class GlHandle {
 public:
  GlHandle() = default;
  explicit GlHandle(GLuint id) : id_(id) {}
  ~GlHandle() { reset(); }
  GlHandle(GlHandle&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  GlHandle& operator=(GlHandle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  GlHandle(const GlHandle&) = delete;
  GlHandle& operator=(const GlHandle&) = delete;
  GLuint get() const { return id_; }
  void reset() {
    if (id_) Delete(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

namespace detail {
inline void delete_texture(GLuint id) { glDeleteTextures(1, &id); }
inline void delete_buffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void delete_framebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void delete_vertex_array(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void delete_program(GLuint id) { glDeleteProgram(id); }
}  // namespace detail

using Texture = GlHandle<detail::delete_texture>;
using Buffer = GlHandle<detail::delete_buffer>;
using Framebuffer = GlHandle<detail::delete_framebuffer>;
using VertexArray = GlHandle<detail::delete_vertex_array>;
using Program = GlHandle<detail::delete_program>;

Texture create_texture(GLenum target);
Buffer create_buffer();
VertexArray create_vertex_array();

// One level of `internal_format`, width × height × depth (1D: height = depth = 1; 2D: depth = 1).
void texture_storage(GLuint tex, GLenum target, GLenum internal_format, uint32_t width, uint32_t height = 1,
                     uint32_t depth = 1);
void texture_parameter(GLuint tex, GLenum target, GLenum name, GLint value);
// The whole of level 0 from `pixels` (or from the bound pixel-unpack buffer at offset `pixels`).
void texture_image(GLuint tex, GLenum target, uint32_t width, uint32_t height, uint32_t depth, GLenum format,
                   GLenum type, const void* pixels);
void compressed_texture_image(GLuint tex, GLenum target, uint32_t width, uint32_t height, uint32_t depth,
                              GLenum internal_format, size_t bytes, const void* data);
void read_texture_image(GLuint tex, GLenum target, GLenum format, GLenum type, size_t bytes, void* out);
void read_compressed_texture_image(GLuint tex, GLenum target, size_t bytes, void* out);
GLint texture_level_parameter(GLuint tex, GLenum target, GLenum name);
void bind_texture_unit(GLuint unit, GLuint tex, GLenum target);
// Sets sampler uniform `name` of the program in use to texture unit `unit` (no such uniform: nothing).
void bind_sampler_uniform(GLuint program, const char* name, GLint unit);

// `bytes` of storage, initialised from `data` if not null; `dynamic`: updated later with buffer_sub_data.
void buffer_storage(GLuint buf, size_t bytes, const void* data, bool dynamic);
void buffer_sub_data(GLuint buf, size_t offset, size_t bytes, const void* data);

// A GL_TEXTURE_BUFFER over `buf` read as RGBA32F texels: how shaders read exact float inputs on OpenGL 3.3
// (texelFetch on a samplerBuffer returns the stored bits; no filtering is involved).
Texture buffer_texture_rgba32f(const Buffer& buf);

// Compiles and links; throws GlError with the compiler's log and the numbered source on failure.
Program build_program(const std::string& vertex_source, const std::string& fragment_source);

// An RGBA8 colour attachment of width × height in its own framebuffer, bound for drawing on creation.
class RenderTarget {
 public:
  RenderTarget(uint32_t width, uint32_t height);
  void bind() const;
  // Overwrites the whole target with RGBA8 texels (x fastest, row 0 at the bottom, as GL has it).
  void upload(const std::vector<uint8_t>& rgba) const;
  std::vector<uint8_t> read_rgba8() const;
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  GLuint framebuffer() const { return fbo_.get(); }  // e.g. to blit a frame into a window
  GLuint color_texture() const { return color_.get(); }

 private:
  uint32_t width_, height_;
  Texture color_;
  Framebuffer fbo_;
};

}  // namespace pvtc::gpu
