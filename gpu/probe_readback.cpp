#include "gpu/probe_readback.h"

#include "gpu/gl_error.h"
#include "gpu/gl_objects.h"
#include "gpu/sample_pass.h"

namespace pvtc::gpu {

ArrayReadback read_compressed_array(GLenum internal_format, uint32_t width, uint32_t height, uint32_t layers,
                                    std::span<const uint8_t> blocks) {
  Texture tex = create_texture(GL_TEXTURE_2D_ARRAY);
  PVTC_GL(glBindTexture(GL_TEXTURE_2D_ARRAY, tex.get()));
  PVTC_GL(glCompressedTexImage3D(GL_TEXTURE_2D_ARRAY, 0, internal_format, GLsizei(width), GLsizei(height),
                                 GLsizei(layers), 0, GLsizei(blocks.size()), blocks.data()));
  PVTC_GL(glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAX_LEVEL, 0));
  PVTC_GL(glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_NEAREST));
  PVTC_GL(glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_NEAREST));
  PVTC_GL(glBindTexture(GL_TEXTURE_2D_ARRAY, 0));

  ArrayReadback r;
  // Path 1: texelFetch in a fragment shader.
  SamplePass pass;
  pass.declarations = "uniform sampler2DArray u_tex;\n";
  pass.body = "  o_color = texelFetch(u_tex, ivec3(in0.xyz), 0);";
  for (uint32_t l = 0; l < layers; ++l)
    for (uint32_t y = 0; y < height; ++y)
      for (uint32_t x = 0; x < width; ++x) pass.inputs.push_back({float(x), float(y), float(l), 0});
  pass.bind = [&](GLuint) { bind_texture_unit(0, tex.get(), GL_TEXTURE_2D_ARRAY); };
  r.fetched = run_sample_pass(pass);
  // Path 2: glGetTexImage (Mesa decodes S3TC with a blit through texelFetch; ASTC it holds decoded).
  std::vector<uint8_t> image(size_t(width) * height * layers * 4);
  PVTC_GL(glPixelStorei(GL_PACK_ALIGNMENT, 1));
  read_texture_image(tex.get(), GL_TEXTURE_2D_ARRAY, GL_RGBA, GL_UNSIGNED_BYTE, image.size(), image.data());
  r.image.resize(r.fetched.size());
  for (size_t i = 0; i < r.image.size(); ++i)
    r.image[i] = {image[4 * i], image[4 * i + 1], image[4 * i + 2], image[4 * i + 3]};
  return r;
}

}  // namespace pvtc::gpu
