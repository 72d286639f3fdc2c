// Owning handles for GL objects (moved, never copied), and the small helpers every GL user of gpu/
// needs: an RGBA8 render target and a program built from sources with its log in the error.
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

private:
  uint32_t width_, height_;
  Texture color_;
  Framebuffer fbo_;
};

}  // namespace pvtc::gpu
