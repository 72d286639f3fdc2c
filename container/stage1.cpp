#include "container/stage1.h"

#include <lzo/lzo1x.h>

#include <memory>
#include <mutex>
#include <string>

namespace pvtc {

std::string_view to_string(Stage1 s) { return name_in(kStage1Names, s, "unknown"); }

std::optional<Stage1> parse_stage1(std::string_view name) {
  if (const auto s = value_in(kStage1Names, name)) return s;
  return value_in(kStage1Efforts, name);
}

namespace {

void init_lzo() {
  static std::once_flag once;
  static int status = LZO_E_OK;
  std::call_once(once, [] { status = lzo_init(); });
  if (status != LZO_E_OK)
    throw std::runtime_error("liblzo2 failed to initialise (lzo_init " + std::to_string(status) + ")");
}

std::string lzo_error_text(int code) {
  switch (code) {
    case LZO_E_INPUT_OVERRUN:
      return "the stream ends before its end marker (input overrun)";
    case LZO_E_OUTPUT_OVERRUN:
      return "the stream decodes to more bytes than the index records (output overrun)";
    case LZO_E_LOOKBEHIND_OVERRUN:
      return "a match refers to bytes before the start of the output (look-behind overrun)";
    case LZO_E_INPUT_NOT_CONSUMED:
      return "bytes follow the stream's end marker (input not consumed)";
    case LZO_E_EOF_NOT_FOUND:
      return "no end marker (EOF not found)";
    case LZO_E_ERROR:
      return "a malformed stream";
  }
  return "LZO error " + std::to_string(code);
}

}  // namespace

std::vector<uint8_t> stage1_compress(Stage1 codec, std::span<const uint8_t> payload) {
  if (codec == Stage1::None) return {payload.begin(), payload.end()};
  init_lzo();
  // LZO1X's documented worst case: incompressible input grows by 1/16 plus a few bytes.
  std::vector<uint8_t> out(payload.size() + payload.size() / 16 + 64 + 3);
  lzo_uint out_len = out.size();
  int r;
  if (codec == Stage1::Lzo1x1) {
    auto work = std::make_unique<lzo_align_t[]>((LZO1X_1_MEM_COMPRESS + sizeof(lzo_align_t) - 1) / sizeof(lzo_align_t));
    r = lzo1x_1_compress(payload.data(), payload.size(), out.data(), &out_len, work.get());
  } else if (codec == Stage1::Lzo1x999) {
    auto work =
        std::make_unique<lzo_align_t[]>((LZO1X_999_MEM_COMPRESS + sizeof(lzo_align_t) - 1) / sizeof(lzo_align_t));
    r = lzo1x_999_compress(payload.data(), payload.size(), out.data(), &out_len, work.get());
  } else {
    throw std::invalid_argument("unknown stage-1 codec " + std::to_string(int(codec)));
  }
  if (r != LZO_E_OK) throw std::runtime_error("LZO compression failed (" + std::to_string(r) + ")");
  out.resize(out_len);
  return out;
}

std::vector<uint8_t> stage1_decompress(Stage1 codec, std::span<const uint8_t> stored, uint64_t decoded_size) {
  std::vector<uint8_t> out;
  stage1_decompress_into(codec, stored, decoded_size, out);
  return out;
}

void stage1_decompress_into(Stage1 codec, std::span<const uint8_t> stored, uint64_t decoded_size,
                            std::vector<uint8_t>& out) {
  if (codec == Stage1::None) {
    if (stored.size() != decoded_size)
      throw Stage1Error("an uncompressed group of " + std::to_string(stored.size()) + " bytes where " +
                        std::to_string(decoded_size) + " are expected");
    out.assign(stored.begin(), stored.end());
    return;
  }
  if (codec != Stage1::Lzo1x1 && codec != Stage1::Lzo1x999)
    throw std::invalid_argument("unknown stage-1 codec " + std::to_string(int(codec)));
  init_lzo();
  // Both LZO1X levels write the same stream format; one safe decoder reads them.
  out.resize(decoded_size);
  lzo_uint out_len = out.size();
  int r = lzo1x_decompress_safe(stored.data(), stored.size(), out.data(), &out_len, nullptr);
  if (r != LZO_E_OK) throw Stage1Error("corrupt LZO stream: " + lzo_error_text(r));
  if (out_len != decoded_size)
    throw Stage1Error("the LZO stream decodes to " + std::to_string(out_len) + " bytes where " +
                      std::to_string(decoded_size) + " are expected");
}

}  // namespace pvtc
