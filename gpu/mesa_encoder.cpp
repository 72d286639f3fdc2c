#include "gpu/mesa_encoder.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "gpu/gl_error.h"
#include "gpu/gl_objects.h"
#include "util/checked.h"
#include "util/error.h"

namespace pvtc::gpu {
namespace {
constexpr GLenum kDxt1 = 0x83F0;  // GL_COMPRESSED_RGB_S3TC_DXT1_EXT
constexpr GLenum kDxt3 = 0x83F2;  // GL_COMPRESSED_RGBA_S3TC_DXT3_EXT
}  // namespace

std::vector<uint8_t> mesa_encode_blocks(GlContext& ctx, Format format, Extent3 extent, std::span<const uint8_t> rgba) {
  if (format == Format::Raw) throw std::invalid_argument("mesa_encode_blocks: raw groups are not compressed");
  const auto texels = checked_product(extent.x, extent.y, extent.z, 4);
  if (!texels || *texels != rgba.size() || extent.voxels() == 0)
    throw std::invalid_argument("mesa_encode_blocks: " + std::to_string(rgba.size()) + " bytes for a " +
                                extent.to_string() + " RGBA8 image");
  ctx.require_extension("GL_EXT_texture_compression_s3tc", "Mesa's S3TC encoder");
  const auto expected = group_bytes(format, extent);
  if (!expected) throw std::invalid_argument("mesa_encode_blocks: " + extent.to_string() + " is too large");

  // Pad x and y to whole blocks by replicating the last column and row.
  const Extent3 padded = padded_extent(format, extent);
  std::vector<uint8_t> image(size_t(padded.voxels()) * 4);
  for (uint32_t z = 0; z < padded.z; ++z)
    for (uint32_t y = 0; y < padded.y; ++y)
      for (uint32_t x = 0; x < padded.x; ++x) {
        const uint64_t from = extent.index(std::min(x, extent.x - 1), std::min(y, extent.y - 1), z) * 4;
        const uint64_t to = padded.index(x, y, z) * 4;
        for (int c = 0; c < 4; ++c) image[to + c] = rgba[from + c];
      }

  const GLenum internal = format == Format::PVTC ? kDxt1 : kDxt3;
  Texture tex = create_texture(GL_TEXTURE_2D_ARRAY);
  PVTC_GL(glBindTexture(GL_TEXTURE_2D_ARRAY, tex.get()));
  PVTC_GL(glPixelStorei(GL_UNPACK_ALIGNMENT, 1));
  PVTC_GL(glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GLint(internal), GLsizei(padded.x), GLsizei(padded.y), GLsizei(padded.z),
                       0, GL_RGBA, GL_UNSIGNED_BYTE, image.data()));
  PVTC_GL(glBindTexture(GL_TEXTURE_2D_ARRAY, 0));
  const GLenum target = GL_TEXTURE_2D_ARRAY;
  const GLint compressed = texture_level_parameter(tex.get(), target, GL_TEXTURE_COMPRESSED);
  const GLint stored_format = texture_level_parameter(tex.get(), target, GL_TEXTURE_INTERNAL_FORMAT);
  if (!compressed || GLenum(stored_format) != internal)
    throw UnsupportedError(ctx.info().renderer + " stored the S3TC texture uncompressed; no encoder to compare with");
  const GLint size = texture_level_parameter(tex.get(), target, GL_TEXTURE_COMPRESSED_IMAGE_SIZE);
  if (uint64_t(size) != *expected)
    throw UnsupportedError("the driver's compressed image is " + std::to_string(size) + " bytes, expected " +
                           std::to_string(*expected) + " for " + extent.to_string());
  std::vector<uint8_t> out(static_cast<size_t>(size));
  PVTC_GL(glPixelStorei(GL_PACK_ALIGNMENT, 1));
  read_compressed_texture_image(tex.get(), target, out.size(), out.data());
  return out;
}

std::vector<uint8_t> interleave_steps(Extent3 extent, std::span<const std::span<const uint8_t>> steps, uint8_t alpha) {
  if (steps.empty() || steps.size() > 3) throw std::invalid_argument("interleave_steps: 1 to 3 steps");
  for (const auto& s : steps)
    if (s.size() != extent.voxels()) throw std::invalid_argument("interleave_steps: a step's size does not match");
  std::vector<uint8_t> out(size_t(extent.voxels()) * 4, 0);
  for (size_t i = 0; i < extent.voxels(); ++i) {
    for (size_t c = 0; c < 3; ++c) out[4 * i + c] = steps[std::min(c, steps.size() - 1)][i];
    out[4 * i + 3] = alpha;
  }
  return out;
}

}  // namespace pvtc::gpu
