// Group textures on the GPU (SPEC §6): a raw group is an R8 GL_TEXTURE_3D (hardware trilinear); a PVTC or
// E-PVTC group is a GL_TEXTURE_2D_ARRAY of z layers in DXT1 / DXT3 (Mesa rejects S3TC on GL_TEXTURE_3D),
// interpolated between layers in the shader. Both GL_LINEAR, CLAMP_TO_EDGE, one level. Payloads stream in
// through two pixel-unpack buffers used in turn, so filling one overlaps the driver's copy from the other.
#pragma once

#include <cstdint>
#include <span>

#include "codec/format.h"
#include "codec/volume.h"
#include "gpu/context.h"
#include "gpu/gl_objects.h"

namespace pvtc::gpu {

// gpu/'s GL side of the format table (codec/ knows nothing of GL).
struct GlFormatInfo {
  Format format;
  GLenum target;           // GL_TEXTURE_3D or GL_TEXTURE_2D_ARRAY
  GLenum internal_format;  // GL_R8, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, GL_COMPRESSED_RGBA_S3TC_DXT3_EXT
  bool compressed;
};
const GlFormatInfo& gl_format_info(Format f);

class GroupTexture {
public:
  // Allocates the texture at padded_extent(format, extent); needs S3TC for PVTC/E-PVTC.
  GroupTexture(GlContext& ctx, Format format, Extent3 extent);
  // Replaces the texture's content with one group payload of group_bytes(format, extent) bytes
  // (std::invalid_argument otherwise), through the next pixel-unpack buffer.
  void upload(std::span<const uint8_t> payload);

  GLuint id() const { return texture_.get(); }
  GLenum target() const { return info_->target; }
  Format format() const { return info_->format; }
  Extent3 extent() const { return extent_; }   // true size
  Extent3 padded() const { return padded_; }   // texture size
  // The texture's content as the driver holds it: R8 voxels or compressed blocks (for tests and checks).
  std::vector<uint8_t> read_back() const;

private:
  const GlFormatInfo* info_;
  Extent3 extent_, padded_;
  uint64_t bytes_;
  Texture texture_;
  Buffer pbo_[2];
  int next_ = 0;
};

}  // namespace pvtc::gpu
