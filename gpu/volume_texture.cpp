#include "gpu/volume_texture.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "codec/vtc_layout.h"
#include "gpu/gl_error.h"
#include "util/error.h"

namespace pvtc::gpu {

namespace {

constexpr std::string_view kS3tc = "GL_EXT_texture_compression_s3tc";
constexpr std::string_view kAstcLdr = "GL_KHR_texture_compression_astc_ldr";
constexpr std::string_view kAstc3dExtension = "GL_OES_texture_compression_astc";
constexpr std::string_view kVtcExtension = "GL_NV_texture_compression_vtc";

// GL_COMPRESSED_RGBA_ASTC_<W>x<H>_KHR (KHR_texture_compression_astc_ldr) and ..._<W>x<H>x<D>_OES
// (OES_texture_compression_astc) are consecutive enums in the order of these footprints.
constexpr Footprint kAstc2d[] = {{4, 4, 1}, {5, 4, 1},  {5, 5, 1},  {6, 5, 1},  {6, 6, 1},   {8, 5, 1},   {8, 6, 1},
                                 {8, 8, 1}, {10, 5, 1}, {10, 6, 1}, {10, 8, 1}, {10, 10, 1}, {12, 10, 1}, {12, 12, 1}};
constexpr Footprint kAstc3d[] = {{3, 3, 3}, {4, 3, 3}, {4, 4, 3}, {4, 4, 4}, {5, 4, 4},
                                 {5, 5, 4}, {5, 5, 5}, {6, 5, 5}, {6, 6, 5}, {6, 6, 6}};
constexpr GLenum kAstc2dFirst = 0x93B0;  // GL_COMPRESSED_RGBA_ASTC_4x4_KHR
constexpr GLenum kAstc3dFirst = 0x93C0;  // GL_COMPRESSED_RGBA_ASTC_3x3x3_OES

GLenum internal_format(std::span<const Footprint> list, GLenum first, Footprint fp) {
  for (size_t i = 0; i < list.size(); ++i)
    if (list[i] == fp) return GLenum(first + i);
  return 0;
}

std::vector<GlFormatInfo> make_gl_formats() {
  std::vector<GlFormatInfo> out = {
      {Format::Raw, GL_TEXTURE_3D, GL_R8, false, ""},
      {Format::PVTC, GL_TEXTURE_2D_ARRAY, 0x83F0 /* GL_COMPRESSED_RGB_S3TC_DXT1_EXT */, true, kS3tc},
      {Format::EPVTC, GL_TEXTURE_2D_ARRAY, 0x83F2 /* GL_COMPRESSED_RGBA_S3TC_DXT3_EXT */, true, kS3tc},
  };
  for (const FormatInfo& f : kFormats) {
    if (!is_astc(f.format)) continue;
    if (const GLenum e = internal_format(kAstc2d, kAstc2dFirst, f.block))
      out.push_back({f.format, GL_TEXTURE_2D_ARRAY, e, true, kAstcLdr});
    else if (const GLenum e3 = internal_format(kAstc3d, kAstc3dFirst, f.block))
      out.push_back({f.format, GL_TEXTURE_3D, e3, true, kAstc3dExtension});
  }
  return out;
}

}  // namespace

std::span<const Footprint> astc_2d_footprints() { return kAstc2d; }

GLenum astc_2d_internal_format(Footprint fp) { return internal_format(kAstc2d, kAstc2dFirst, fp); }

const GlFormatInfo& gl_format_info(Format f) {
  static const std::vector<GlFormatInfo> table = make_gl_formats();
  for (const auto& i : table)
    if (i.format == f) return i;
  throw std::invalid_argument("no GL format for format code " + std::to_string(int(f)));
}

std::string format_unsupported(const GlInfo& info, Format f) {
  const GlFormatInfo& i = gl_format_info(f);
  if (!i.extension.empty() && !info.has_extension(i.extension)) return "lacks " + std::string(i.extension);
  if (i.target == GL_TEXTURE_3D && i.compressed)
    return "3D ASTC footprints (" + std::string(i.extension) + ") are not drawn by the GL path yet";
  return "";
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
  if (!info_->extension.empty())
    ctx.require_extension(info_->extension, std::string(format_info(format).block_codec) + " textures (" +
                                                std::string(to_string(format)) + ")");
  if (const std::string why = format_unsupported(ctx.info(), format); !why.empty())  // 3D ASTC: no driver to test on
    throw UnsupportedError("the GL path draws no " + std::string(to_string(format)) + " groups: " + why +
                           " (the reference renderer draws them)");
  if (layout == Layout::VtcBricks) {
    if (format != Format::PVTC && format != Format::EPVTC)
      throw std::invalid_argument("GroupTexture: the VTC layout is for PVTC/E-PVTC groups");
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
