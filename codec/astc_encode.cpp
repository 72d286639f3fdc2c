#include "codec/astc_encode.h"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

#include <astcenc.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

namespace pvtc::astc {

float encoder_effort(Quality q) {
  switch (q) {
    case Quality::Fast:
      return ASTCENC_PRE_FAST;
    case Quality::High:
      return ASTCENC_PRE_MEDIUM;
    case Quality::Max:
      return ASTCENC_PRE_THOROUGH;
  }
  throw std::invalid_argument("unknown quality code " + std::to_string(int(q)));
}

std::string_view encoder_preset_name(Quality q) {
  switch (q) {
    case Quality::Fast:
      return "fast";
    case Quality::High:
      return "medium";
    case Quality::Max:
      return "thorough";
  }
  return "unknown";
}

namespace {

void check(astcenc_error e, const char* what) {
  if (e != ASTCENC_SUCCESS)
    throw std::runtime_error(std::string("astcenc ") + what + ": " + astcenc_get_error_string(e));
}

struct ContextFree {
  void operator()(astcenc_context* c) const { astcenc_context_free(c); }
};
using Context = std::unique_ptr<astcenc_context, ContextFree>;

astcenc_config make_config(const FormatInfo& info, Quality q) {
  astcenc_config config{};
  check(astcenc_config_init(ASTCENC_PRF_LDR, info.block.x, info.block.y, info.block.z, encoder_effort(q), 0, &config),
        "config");
  // Every step counts alike; with 3 steps alpha is the constant 255 and carries no data, so its error is not
  // weighted (the decoders ignore it).
  config.cw_r_weight = config.cw_g_weight = config.cw_b_weight = 1.0f;
  config.cw_a_weight = info.steps_per_group == 4 ? 1.0f : 0.0f;
  return config;
}

}  // namespace

std::vector<uint8_t> encode_group(Format f, Quality q, Extent3 extent,
                                  std::span<const std::span<const uint8_t>> steps) {
  const FormatInfo& info = format_info(f);
  if (!is_astc(f)) throw std::invalid_argument("astc::encode_group: " + std::string(info.name) + " is not ASTC");
  if (steps.size() != info.steps_per_group)
    throw std::invalid_argument("astc::encode_group: " + std::to_string(steps.size()) + " steps for " +
                                std::string(info.name));
  std::vector<uint8_t> out(*group_bytes(f, extent));
  if (extent.voxels() == 0) return out;
  const astcenc_config config = make_config(info, q);
  // Contexts are costly to make (astcenc builds its block-mode tables): one per TBB worker, made on first use.
  tbb::enumerable_thread_specific<Context> contexts;
  const Extent3 padded = padded_extent(f, extent);
  const Footprint fp = info.block;
  const uint64_t slab_bytes = uint64_t(blocks_x(f, extent)) * blocks_y(f, extent) * info.block_bytes;
  const uint32_t slabs = blocks_z(f, extent), n = info.steps_per_group;
  // One slab (a layer of blocks for 2D footprints, fp.z layers for 3D) per task.
  tbb::parallel_for(uint32_t(0), slabs, [&](uint32_t s) {
    Context& ctx = contexts.local();
    if (!ctx) {
      astcenc_context* c = nullptr;
      check(astcenc_context_alloc(&config, 1, &c), "context");
      ctx.reset(c);
    }
    const size_t layer = size_t(padded.x) * padded.y * 4;
    std::vector<uint8_t> texels(layer * fp.z);
    std::vector<void*> slices(fp.z);
    for (uint32_t dz = 0; dz < fp.z; ++dz) {
      slices[dz] = texels.data() + dz * layer;
      // padding replicates the last column, row and layer, as encode_blocks pads the BC formats (SPEC §4)
      const uint32_t z = std::min(s * fp.z + dz, extent.z - 1);
      uint8_t* p = texels.data() + dz * layer;
      for (uint32_t y = 0; y < padded.y; ++y)
        for (uint32_t x = 0; x < padded.x; ++x, p += 4) {
          const uint64_t v = extent.index(std::min(x, extent.x - 1), std::min(y, extent.y - 1), z);
          for (uint32_t c = 0; c < 4; ++c) p[c] = c < n ? steps[c][v] : 255;
        }
    }
    astcenc_image image{padded.x, padded.y, fp.z, ASTCENC_TYPE_U8, slices.data()};
    const astcenc_swizzle identity{ASTCENC_SWZ_R, ASTCENC_SWZ_G, ASTCENC_SWZ_B, ASTCENC_SWZ_A};
    check(astcenc_compress_image(ctx.get(), &image, &identity, out.data() + s * slab_bytes, slab_bytes, 0), "compress");
    check(astcenc_compress_reset(ctx.get()), "reset");
  });
  return out;
}

}  // namespace pvtc::astc
