#include "gpu/volume_texture.h"

#include <stdexcept>
#include <string>

#include "codec/vtc_layout.h"
#include "gpu/gl_error.h"
#include "util/error.h"

namespace pvtc::gpu {

const GlFormatInfo& gl_format_info(Format f) {
  static const GlFormatInfo table[] = {
      {Format::Raw, GL_TEXTURE_3D, GL_R8, false},
      {Format::PVTC, GL_TEXTURE_2D_ARRAY, 0x83F0 /* GL_COMPRESSED_RGB_S3TC_DXT1_EXT */, true},
      {Format::EPVTC, GL_TEXTURE_2D_ARRAY, 0x83F2 /* GL_COMPRESSED_RGBA_S3TC_DXT3_EXT */, true},
  };
  for (const auto& i : table)
    if (i.format == f) return i;
  throw std::invalid_argument("no GL format for format code " + std::to_string(int(f)));
}

namespace {
constexpr std::string_view kVtcExtension = "GL_NV_texture_compression_vtc";
}

bool vtc_supported(const GlContext& ctx) { return ctx.info().has_extension(kVtcExtension); }

GroupTexture::GroupTexture(GlContext& ctx, Format format, Extent3 extent, Layout layout)
    : info_(&gl_format_info(format)),
      layout_(layout),
      target_(info_->target),
      extent_(extent),
      padded_(padded_extent(format, extent)) {
  const auto bytes = group_bytes(format, extent);
  if (!bytes || extent.voxels() == 0) throw std::invalid_argument("GroupTexture: bad extent " + extent.to_string());
  bytes_ = *bytes;
  if (info_->compressed) ctx.require_extension("GL_EXT_texture_compression_s3tc", "PVTC/E-PVTC textures");
  if (layout == Layout::VtcBricks) {
    if (!info_->compressed) throw std::invalid_argument("GroupTexture: the VTC layout is for PVTC/E-PVTC groups");
    ctx.require_extension(kVtcExtension, "PVTC/E-PVTC groups as 3D textures (--texture vtc)");
    target_ = GL_TEXTURE_3D;
    retiled_.resize(size_t(bytes_));
  } else {
    layout_ = info_->compressed ? Layout::BlockArray : Layout::Linear;  // the portable layout of the format
  }
  texture_ = create_texture(target_);
  const GLuint tex = texture_.get();
  texture_storage(tex, target_, info_->internal_format, padded_.x, padded_.y, padded_.z);
  texture_parameter(tex, target_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  texture_parameter(tex, target_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
    texture_parameter(tex, target_, wrap, GL_CLAMP_TO_EDGE);
  texture_parameter(tex, target_, GL_TEXTURE_MAX_LEVEL, 0);
  for (auto& pbo : pbo_) {
    pbo = create_buffer();
    buffer_storage(pbo.get(), size_t(bytes_), nullptr, true);
  }
}

void GroupTexture::upload(std::span<const uint8_t> payload) {
  if (payload.size() != bytes_)
    throw std::invalid_argument("GroupTexture::upload: " + std::to_string(payload.size()) + " bytes, a " +
                                std::string(to_string(info_->format)) + " group of " + extent_.to_string() + " has " +
                                std::to_string(bytes_));
  const GLuint pbo = pbo_[next_].get();
  next_ ^= 1;
  if (layout_ == Layout::VtcBricks) {
    block_array_to_vtc(info_->format, extent_, payload, retiled_);
    payload = retiled_;
  }
  buffer_sub_data(pbo, 0, size_t(bytes_), payload.data());
  PVTC_GL(glBindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo));
  PVTC_GL(glPixelStorei(GL_UNPACK_ALIGNMENT, 1));
  if (info_->compressed)
    compressed_texture_image(texture_.get(), target_, padded_.x, padded_.y, padded_.z, info_->internal_format,
                             size_t(bytes_), nullptr);
  else
    texture_image(texture_.get(), target_, padded_.x, padded_.y, padded_.z, GL_RED, GL_UNSIGNED_BYTE, nullptr);
  PVTC_GL(glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0));
}

std::vector<uint8_t> GroupTexture::read_back() const {
  std::vector<uint8_t> out(static_cast<size_t>(bytes_));
  PVTC_GL(glPixelStorei(GL_PACK_ALIGNMENT, 1));
  if (info_->compressed)
    read_compressed_texture_image(texture_.get(), target_, out.size(), out.data());
  else
    read_texture_image(texture_.get(), target_, GL_RED, GL_UNSIGNED_BYTE, out.size(), out.data());
  if (layout_ == Layout::VtcBricks) {
    std::vector<uint8_t> array(out.size());
    vtc_to_block_array(info_->format, extent_, out, array);
    return array;
  }
  return out;
}

}  // namespace pvtc::gpu
