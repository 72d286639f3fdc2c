// Group textures on the GPU (SPEC §6): a raw group is an R8 GL_TEXTURE_3D (hardware trilinear); a PVTC or
// E-PVTC group is a GL_TEXTURE_2D_ARRAY of z layers in DXT1 / DXT3 (Mesa rejects S3TC on GL_TEXTURE_3D),
// interpolated between layers in the shader. Where the driver exposes NV_texture_compression_vtc, a PVTC or
// E-PVTC group can instead be a compressed GL_TEXTURE_3D in the VTC brick order (codec/vtc_layout.h), filtered
// by the hardware in all three directions. An ASTC group with a 2D footprint is a GL_TEXTURE_2D_ARRAY of
// GL_COMPRESSED_RGBA_ASTC_<W>x<H>_KHR blocks, sampled as a PVTC one (its step in R, G, B or A); 3D footprints
// would be GL_TEXTURE_3D (OES_texture_compression_astc) and are refused. Both GL_LINEAR, CLAMP_TO_EDGE, one level.
// Payloads stream in through two pixel-unpack buffers used in turn, so filling one overlaps the driver's copy from the
// other.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "codec/format.h"
#include "codec/volume.h"
#include "gpu/context.h"
#include "gpu/gl_objects.h"

namespace pvtc::gpu {

// gpu/'s GL side of the format table (codec/ knows nothing of GL).
struct GlFormatInfo {
  Format format;
  GLenum target;           // GL_TEXTURE_3D or GL_TEXTURE_2D_ARRAY
  GLenum internal_format;  // GL_R8, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, ..._RGBA_ASTC_5x5_KHR, ...
  bool compressed;
  std::string_view extension;  // the GL extension the texture needs (empty: core GL)
};
const GlFormatInfo& gl_format_info(Format f);
// The 2D ASTC footprints of KHR_texture_compression_astc_ldr, in the order of its enums, and the
// GL_COMPRESSED_RGBA_ASTC_<W>x<H>_KHR of one (0 for a footprint it does not have).
std::span<const Footprint> astc_2d_footprints();
GLenum astc_2d_internal_format(Footprint fp);
// Empty where the GL path takes groups of format f on this context, else why not (the extension it lacks;
// 3D ASTC footprints: not drawn by the GL path yet).
std::string format_unsupported(const GlInfo& info, Format f);

// Whether this context can hold PVTC/E-PVTC groups as VTC 3D textures.
bool vtc_supported(const GlContext& ctx);

class GroupTexture {
 public:
  // Allocates the texture at padded_extent(format, extent); needs the format's extension (S3TC for PVTC/E-PVTC,
  // KHR_texture_compression_astc_ldr for 2D ASTC footprints, OES_texture_compression_astc for 3D ones:
  // UnsupportedError naming it). `layout` is the
  // texture's: Layout::VtcBricks (PVTC/E-PVTC only; UnsupportedError naming the extension where
  // NV_texture_compression_vtc is not exposed) or anything else for the format's portable layout (R8 3D
  // texture for raw, 2D array for PVTC/E-PVTC), which layout() then reports.
  GroupTexture(GlContext& ctx, Format format, Extent3 extent, Layout layout = Layout::BlockArray);
  // Replaces the texture's content with one group payload of group_bytes(format, extent) bytes
  // (std::invalid_argument otherwise), through the next pixel-unpack buffer. The payload is always in the
  // container's order (block array); a VTC texture re-tiles it on the way.
  void upload(std::span<const uint8_t> payload);

  GLuint id() const { return texture_.get(); }
  GLenum target() const { return target_; }
  Layout layout() const { return layout_; }
  Format format() const { return info_->format; }
  Extent3 extent() const { return extent_; }  // true size
  Extent3 padded() const { return padded_; }  // texture size
  // The texture's content as the driver holds it: R8 voxels or compressed blocks (for tests and checks),
  // compressed blocks returned in the container's order whatever the texture's layout.
  std::vector<uint8_t> read_back() const;

 private:
  const GlFormatInfo* info_;
  Layout layout_;
  GLenum target_;
  std::vector<uint8_t> retiled_;  // VTC only: the payload in brick order
  Extent3 extent_, padded_;
  uint64_t bytes_;
  Texture texture_;
  Buffer pbo_[2];
  int next_ = 0;
};

}  // namespace pvtc::gpu
