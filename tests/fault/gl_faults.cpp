// Seeded faults in the real GL path (docs/conformance.md, "Seeded faults"): an LD_PRELOAD library that
// turns the OpenGL the program sees into a driver (or a slice shader) with one known bug, so that a test
// can check that `pvtc conform` catches it and names the stage. Built for tests only, never installed.
//
// PVTC_GL_FAULT=NAME picks the fault (the catalogue below). gpu/ calls OpenGL through libepoxy, whose
// entry points are global function pointers (epoxy_glShaderSource, ...); the library points the few it
// needs at wrappers when it is loaded, and each wrapper calls the real function that EGL gives for the
// name. Shader faults rewrite the GLSL text the program passes to glShaderSource; data faults rewrite the
// bytes of compressed uploads; state faults change one argument. At exit it prints to stderr
//   pvtc-gl-fault: NAME applied N times[; block BX,BY,Z]
// so a test can tell a fault that never took effect (N = 0: the text it rewrites has changed) from one
// the suite missed.
#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace {

struct Replacement {
  std::string_view from, to;
};

struct Fault {
  std::string_view name;
  std::string_view summary;
  std::vector<Replacement> shader;  // applied, all occurrences, to every shader one of them matches
  std::string_view only_if = {};    // ... that also contains this text
};

// The slice shader's and the probes' GLSL as gpu/slice_renderer.cpp and gpu/sample_pass.cpp write it.
const std::vector<Fault>& catalogue() {
  static const std::vector<Fault> faults = {
      {"block-bit", "one bit of one uploaded block flipped (texel 0's index)", {}},
      {"block-swap", "one uploaded block's endpoint pair swapped", {}},
      {"dxt1-4colour", "DXT1 3-colour blocks (c0 <= c1) decoded as 4-colour blocks", {}},
      {"astc-block", "one uploaded ASTC block replaced by a white void-extent block", {}},
      {"layer-half-up",
       "the shader's layer coordinate rounded floor(r + 0.5) instead of RNE",
       {{"int(roundEven(zs))", "int(floor(zs + 0.5))"}}},
      {"fma-coordinates",
       "fma() in the volume coordinate (x·du + base fused)",
       {{"precise vec3 s = texelFetch(u_slices, SLICE).xyz + x;",
         "precise vec3 s = fma(vec3(FRAG_XY.x), u_du, texelFetch(u_slices, SLICE).xyz);"}}},
      {"ccc-before-filter",
       "E-PVTC: each layer corrected before the layer interpolation, not after",
       {{"    int ca = to8(a[CHANNEL]), cb = to8(b[CHANNEL]);\n    int c = ca + ((w * (cb - ca) + 128) >> 8);\n"
         "#if EPVTC\n",
         "    int ca = to8(a[CHANNEL]), cb = to8(b[CHANNEL]);\n#if EPVTC\n"
         "    ca = clamp(ca + int(round(float(to8(a.a)) * u_ccc_scale)) - int(CCC_BIAS8), 0, 255);\n"
         "    cb = clamp(cb + int(round(float(to8(b.a)) * u_ccc_scale)) - int(CCC_BIAS8), 0, 255);\n#endif\n"
         "    int c = ca + ((w * (cb - ca) + 128) >> 8);\n#if EPVTC\n"},
        {"    precise float shifted = sum - CCC_BIAS8;\n    value = shifted * u_inv255;",
         "    value = float(c) * u_inv255;"}}},
      {"ccc-thesis",
       "E-PVTC: the thesis CCC scale (1/16) where the file says exact (15/255)",
       {{"uniform float u_ccc_scale;", "const float u_ccc_scale = 0.0625;"}}},
      {"half-texel",
       "texture coordinates offset by half a texel",
       {{"precise vec2 st = v.xy * u_xy_scale;",
         "precise vec2 st = v.xy * u_xy_scale + 0.5 / vec2(textureSize(u_volume, 0).xy);"},
        {"vec3 tc = v;", "vec3 tc = v + 0.5 / vec3(textureSize(u_volume, 0));"}}},
      {"blend-straight", "straight-alpha blending (SRC_ALPHA, ONE_MINUS_SRC_ALPHA) instead of premultiplied", {}},
      {"front-to-back",
       "slices composited front to back",
       {{"flat out int v_slice;\n", "flat out int v_slice;\nuniform samplerBuffer u_slices;\n"},
        {"v_slice = gl_InstanceID;", "v_slice = textureSize(u_slices) - 1 - gl_InstanceID;"}}},
      {"transfer-nearest", "1D textures (the transfer function) filtered GL_NEAREST instead of GL_LINEAR", {}},
      {"output-truncate",
       "fragment colours converted to RGBA8 by truncation instead of rounding",
       {{"layout(location = 0) out vec4 o_color;",
         "layout(location = 0) out vec4 o_color;\nvoid pvtc_fault_main();\n"
         "void main(){ pvtc_fault_main(); o_color = floor(clamp(o_color, 0.0, 1.0) * 255.0) / 255.0; }"},
        {"void main() {", "void pvtc_fault_main() {"}},
       "out vec4 o_color;"},
      {"slice-missing",
       "the middle slice not drawn (its triangle clipped away)",
       {{"flat out int v_slice;\n", "flat out int v_slice;\nuniform samplerBuffer u_slices;\n"},
        {"v_slice = gl_InstanceID;",
         "v_slice = gl_InstanceID;\n  if (gl_InstanceID == textureSize(u_slices) / 2) gl_Position = vec4(0.0, 0.0, "
         "2.0, 1.0);"}}},
      {"trilinear-nearest", "3D textures (raw volumes) filtered GL_NEAREST instead of GL_LINEAR", {}},
  };
  return faults;
}

const Fault* g_fault = nullptr;
unsigned long g_applied = 0;
char g_detail[160];  // no destructor: report() runs at exit, after static objects may be gone

bool is(std::string_view name) { return g_fault && g_fault->name == name; }

template <typename Fn>
Fn real(const char* name) {
  static_assert(sizeof(Fn) == sizeof(void*));
  void* p = reinterpret_cast<void*>(eglGetProcAddress(name));
  if (!p) {
    std::fprintf(stderr, "pvtc-gl-fault: EGL has no %s\n", name);
    std::abort();
  }
  Fn f;
  std::memcpy(&f, &p, sizeof f);
  return f;
}

// ---- shader faults

std::string replace_all(std::string text, std::string_view from, std::string_view to, unsigned long& count) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
    ++count;
  }
  return text;
}

void GLAPIENTRY shader_source(GLuint shader, GLsizei count, const GLchar* const* strings, const GLint* lengths) {
  static auto next = real<PFNGLSHADERSOURCEPROC>("glShaderSource");
  std::string text;
  for (GLsizei i = 0; i < count; ++i)
    text += lengths && lengths[i] >= 0 ? std::string(strings[i], size_t(lengths[i])) : std::string(strings[i]);
  // output-truncate rewrites fragment shaders only (those that declare o_color): only_if.
  // fma() needs GLSL 4.00: on a 3.3 context (softpipe) the fault does not apply.
  const bool glsl4 = text.find("#version 4") != std::string::npos;
  if ((g_fault->only_if.empty() || text.find(g_fault->only_if) != std::string::npos) &&
      (glsl4 || !is("fma-coordinates"))) {
    unsigned long n = 0;
    for (const Replacement& r : g_fault->shader) text = replace_all(std::move(text), r.from, r.to, n);
    g_applied += n > 0;
  }
  const GLchar* s = text.c_str();
  next(shader, 1, &s, nullptr);
}

// ---- data faults: the bytes of compressed uploads

bool is_s3tc(GLenum f) { return f >= 0x83F0 && f <= 0x83F3; }
// GL_COMPRESSED_RGBA_ASTC_4x4_KHR .. _12x12_KHR, whose footprints these are (KHR_texture_compression_astc_ldr).
bool is_astc(GLenum f) { return f >= 0x93B0 && f <= 0x93BD; }
constexpr int kAstcFootprint[14][2] = {{4, 4}, {5, 4},  {5, 5},  {6, 5},  {6, 6},   {8, 5},   {8, 6},
                                       {8, 8}, {10, 5}, {10, 6}, {10, 8}, {10, 10}, {12, 10}, {12, 12}};
size_t block_bytes(GLenum f) { return f == 0x83F0 || f == 0x83F1 ? 8 : 16; }
int block_width(GLenum f) { return is_astc(f) ? kAstcFootprint[f - 0x93B0][0] : 4; }
int block_height(GLenum f) { return is_astc(f) ? kAstcFootprint[f - 0x93B0][1] : 4; }

// An LDR void-extent ASTC block of colour (1, 1, 1, 1): bits 0-8 0x1FC, bit 9 0 (LDR), bits 10-63 1 (no
// extent coordinates), the four 16-bit channels 0xFFFF.
constexpr uint8_t kWhiteVoidExtent[16] = {0xFC, 0xFD, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,
                                          0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};

std::array<int, 3> rgb565(uint16_t c) {
  const int r = c >> 11, g = (c >> 5) & 63, b = c & 31;
  return {(r << 3) | (r >> 2), (g << 2) | (g >> 4), (b << 3) | (b >> 2)};
}

// The colour part (the last 8 bytes) of a block: endpoints and the 2-bit index of texel 0.
struct Colour {
  uint8_t* p;
  uint16_t c0() const { return uint16_t(p[0] | p[1] << 8); }
  uint16_t c1() const { return uint16_t(p[2] | p[3] << 8); }
};

// Texel 0's index LSB flipped moves it to another palette entry in every channel (ideal palette, the
// block's mode): the flip shows in whichever step of the group is drawn.
bool flip_is_visible(Colour c, bool dxt1) {
  const auto a = rgb565(c.c0()), b = rgb565(c.c1());
  const bool four = !dxt1 || c.c0() > c.c1();
  auto entry = [&](int i, int ch) {
    if (i == 0) return 3.0 * a[ch];
    if (i == 1) return 3.0 * b[ch];
    if (!four) return i == 2 ? 1.5 * (a[ch] + b[ch]) : 0.0;
    return i == 2 ? 2.0 * a[ch] + b[ch] : a[ch] + 2.0 * b[ch];
  };
  const int i = c.p[4] & 3;
  for (int ch = 0; ch < 3; ++ch)
    if (std::abs(entry(i, ch) - entry(i ^ 1, ch)) < 3.0 * 4) return false;
  return true;
}

// The block nearest the centre of the upload that the fault changes visibly (by rings of Chebyshev
// distance, in x, y, then z order).
bool pick_block(std::vector<uint8_t>& data, GLenum format, int bx, int by, int bz, int& x, int& y, int& z) {
  const size_t bb = block_bytes(format);
  const bool dxt1 = bb == 8;
  const int cx = bx / 2, cy = by / 2, cz = bz / 2;
  for (int r = 0; r <= std::max({bx, by, bz}); ++r)
    for (int k = std::max(0, cz - r); k <= std::min(bz - 1, cz + r); ++k)
      for (int j = std::max(0, cy - r); j <= std::min(by - 1, cy + r); ++j)
        for (int i = std::max(0, cx - r); i <= std::min(bx - 1, cx + r); ++i) {
          if (std::max({std::abs(i - cx), std::abs(j - cy), std::abs(k - cz)}) != r) continue;
          const uint8_t* block = data.data() + ((size_t(k) * by + j) * bx + i) * bb;
          Colour c{const_cast<uint8_t*>(block) + (bb - 8)};
          const bool ok = is_astc(format)   ? std::memcmp(block, kWhiteVoidExtent, 16) != 0
                          : is("block-bit") ? flip_is_visible(c, dxt1)
                                            : c.c0() != c.c1();
          if (ok) {
            x = i, y = j, z = k;
            return true;
          }
        }
  return false;
}

// DXT1 3-colour blocks as a 4-colour decoder reads them: c0 < c1 swapped with indices 0↔1, 2↔3 (the
// 4-colour palette of (c1, c0) lists the same colours in that order); c0 == c1: index 3 (black) → 0.
bool as_four_colour(uint8_t* p) {
  Colour c{p};
  if (c.c0() > c.c1()) return false;
  if (c.c0() == c.c1()) {
    bool changed = false;
    for (int t = 0; t < 16; ++t) {
      uint8_t& byte = p[4 + t / 4];
      const int s = 2 * (t % 4);
      if (((byte >> s) & 3) == 3) byte = uint8_t(byte & ~(3 << s)), changed = true;
    }
    return changed;
  }
  std::swap(p[0], p[2]);
  std::swap(p[1], p[3]);
  for (int i = 4; i < 8; ++i) p[i] ^= 0x55;  // each 2-bit index i → i ^ 1
  return true;
}

// The bytes of an upload from a pixel-unpack buffer (gpu/volume_texture.cpp streams through two), read
// back so they can be altered; the caller then uploads the copy with the buffer unbound.
GLuint bound_unpack_buffer() {
  static auto get = real<PFNGLGETINTEGERVPROC>("glGetIntegerv");
  GLint pbo = 0;
  get(GL_PIXEL_UNPACK_BUFFER_BINDING, &pbo);
  return GLuint(pbo);
}

const void* alter_bytes(GLenum format, GLsizei w, GLsizei h, GLsizei d, GLsizei size, const void* data,
                        std::vector<uint8_t>& copy);

// `data` as the call would read it: host memory, or an offset into the bound unpack buffer (then *pbo is
// that buffer and the altered bytes must be uploaded with it unbound).
const void* alter(GLenum format, GLsizei w, GLsizei h, GLsizei d, GLsizei size, const void* data,
                  std::vector<uint8_t>& copy, GLuint* pbo = nullptr) {
  if (is("astc-block") ? !is_astc(format) : !is_s3tc(format)) return data;
  const GLuint buffer = bound_unpack_buffer();
  if (!buffer) return alter_bytes(format, w, h, d, size, data, copy);
  static auto get_sub = real<PFNGLGETBUFFERSUBDATAPROC>("glGetBufferSubData");
  static auto bind = real<PFNGLBINDBUFFERPROC>("glBindBuffer");
  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  get_sub(GL_PIXEL_UNPACK_BUFFER, GLintptr(reinterpret_cast<uintptr_t>(data)), size, bytes.data());
  const void* altered = alter_bytes(format, w, h, d, size, bytes.data(), copy);
  if (altered == bytes.data()) return data;  // unchanged: upload from the buffer as asked
  bind(GL_PIXEL_UNPACK_BUFFER, 0);
  if (pbo) *pbo = buffer;
  return altered;
}

// Rebinds the unpack buffer alter() unbound.
void rebind(GLuint pbo) {
  static auto bind = real<PFNGLBINDBUFFERPROC>("glBindBuffer");
  if (pbo) bind(GL_PIXEL_UNPACK_BUFFER, pbo);
}

const void* alter_bytes(GLenum format, GLsizei w, GLsizei h, GLsizei d, GLsizei size, const void* data,
                        std::vector<uint8_t>& copy) {
  if (!data) return data;
  const int bx = (w + block_width(format) - 1) / block_width(format),
            by = (h + block_height(format) - 1) / block_height(format), bz = std::max(d, 1);
  const size_t bb = block_bytes(format);
  if (size_t(size) < size_t(bx) * by * bz * bb) return data;
  copy.assign(static_cast<const uint8_t*>(data), static_cast<const uint8_t*>(data) + size);
  if (is("dxt1-4colour")) {
    if (bb != 8) return data;
    unsigned long n = 0;
    for (size_t b = 0; b < copy.size() / 8; ++b) n += as_four_colour(copy.data() + 8 * b);
    g_applied += n > 0;
    return copy.data();
  }
  int x = 0, y = 0, z = 0;
  if (!pick_block(copy, format, bx, by, bz, x, y, z)) return data;
  uint8_t* p = copy.data() + ((size_t(z) * by + y) * bx + x) * bb + (bb - 8);
  if (is("astc-block"))
    std::memcpy(p - 8, kWhiteVoidExtent, 16);
  else if (is("block-bit"))
    p[4] ^= 1;
  else
    std::swap(p[0], p[2]), std::swap(p[1], p[3]);
  ++g_applied;
  std::snprintf(g_detail, sizeof g_detail, "block %d,%d,%d of a %dx%dx%d upload", x, y, z, w, h, bz);
  return copy.data();
}

// Frame data arrives through the 3D sub-image calls (gpu/gl_objects.cpp compressed_texture_image); the
// decoder fault also reaches the probes' 2D and full-image uploads.
bool probe_uploads_too() { return is("dxt1-4colour"); }

void GLAPIENTRY compressed_texture_sub_image_3d(GLuint t, GLint l, GLint x, GLint y, GLint z, GLsizei w, GLsizei h,
                                                GLsizei d, GLenum f, GLsizei n, const void* data) {
  static auto next = real<PFNGLCOMPRESSEDTEXTURESUBIMAGE3DPROC>("glCompressedTextureSubImage3D");
  std::vector<uint8_t> copy;
  GLuint pbo = 0;
  next(t, l, x, y, z, w, h, d, f, n, alter(f, w, h, d, n, data, copy, &pbo));
  rebind(pbo);
}
void GLAPIENTRY compressed_tex_sub_image_3d(GLenum t, GLint l, GLint x, GLint y, GLint z, GLsizei w, GLsizei h,
                                            GLsizei d, GLenum f, GLsizei n, const void* data) {
  static auto next = real<PFNGLCOMPRESSEDTEXSUBIMAGE3DPROC>("glCompressedTexSubImage3D");
  std::vector<uint8_t> copy;
  GLuint pbo = 0;
  next(t, l, x, y, z, w, h, d, f, n, alter(f, w, h, d, n, data, copy, &pbo));
  rebind(pbo);
}
void GLAPIENTRY compressed_texture_sub_image_2d(GLuint t, GLint l, GLint x, GLint y, GLsizei w, GLsizei h, GLenum f,
                                                GLsizei n, const void* data) {
  static auto next = real<PFNGLCOMPRESSEDTEXTURESUBIMAGE2DPROC>("glCompressedTextureSubImage2D");
  std::vector<uint8_t> copy;
  GLuint pbo = 0;
  next(t, l, x, y, w, h, f, n, probe_uploads_too() ? alter(f, w, h, 1, n, data, copy, &pbo) : data);
  rebind(pbo);
}
void GLAPIENTRY compressed_tex_sub_image_2d(GLenum t, GLint l, GLint x, GLint y, GLsizei w, GLsizei h, GLenum f,
                                            GLsizei n, const void* data) {
  static auto next = real<PFNGLCOMPRESSEDTEXSUBIMAGE2DPROC>("glCompressedTexSubImage2D");
  std::vector<uint8_t> copy;
  GLuint pbo = 0;
  next(t, l, x, y, w, h, f, n, probe_uploads_too() ? alter(f, w, h, 1, n, data, copy, &pbo) : data);
  rebind(pbo);
}
void GLAPIENTRY compressed_tex_image_3d(GLenum t, GLint l, GLenum f, GLsizei w, GLsizei h, GLsizei d, GLint b,
                                        GLsizei n, const void* data) {
  static auto next = real<PFNGLCOMPRESSEDTEXIMAGE3DPROC>("glCompressedTexImage3D");
  std::vector<uint8_t> copy;
  GLuint pbo = 0;
  next(t, l, f, w, h, d, b, n, probe_uploads_too() ? alter(f, w, h, d, n, data, copy, &pbo) : data);
  rebind(pbo);
}
void GLAPIENTRY compressed_tex_image_2d(GLenum t, GLint l, GLenum f, GLsizei w, GLsizei h, GLint b, GLsizei n,
                                        const void* data) {
  static auto next = real<PFNGLCOMPRESSEDTEXIMAGE2DPROC>("glCompressedTexImage2D");
  std::vector<uint8_t> copy;
  GLuint pbo = 0;
  next(t, l, f, w, h, b, n, probe_uploads_too() ? alter(f, w, h, 1, n, data, copy, &pbo) : data);
  rebind(pbo);
}

// ---- state faults

void GLAPIENTRY blend_func(GLenum src, GLenum dst) {
  static auto next = real<PFNGLBLENDFUNCPROC>("glBlendFunc");
  if (src == GL_ONE && dst == GL_ONE_MINUS_SRC_ALPHA) src = GL_SRC_ALPHA, ++g_applied;
  next(src, dst);
}

// Textures of the target the filter fault changes, by name (DSA calls do not repeat the target).
std::set<GLuint> g_targeted;
GLenum filter_target() { return is("transfer-nearest") ? GL_TEXTURE_1D : GL_TEXTURE_3D; }
GLint nearest(GLenum pname, GLint value) {
  if ((pname == GL_TEXTURE_MIN_FILTER || pname == GL_TEXTURE_MAG_FILTER) && value == GL_LINEAR) {
    ++g_applied;
    return GL_NEAREST;
  }
  return value;
}

void GLAPIENTRY create_textures(GLenum target, GLsizei n, GLuint* ids) {
  static auto next = real<PFNGLCREATETEXTURESPROC>("glCreateTextures");
  next(target, n, ids);
  // Names are reused after glDeleteTextures: a name created for another target is no longer one of ours.
  for (GLsizei i = 0; i < n; ++i)
    if (target == filter_target())
      g_targeted.insert(ids[i]);
    else
      g_targeted.erase(ids[i]);
}
void GLAPIENTRY bind_texture(GLenum target, GLuint id) {
  static auto next = real<PFNGLBINDTEXTUREPROC>("glBindTexture");
  next(target, id);
  if (target == filter_target() && id)
    g_targeted.insert(id);
  else if (id)
    g_targeted.erase(id);
}
void GLAPIENTRY texture_parameteri(GLuint tex, GLenum pname, GLint value) {
  static auto next = real<PFNGLTEXTUREPARAMETERIPROC>("glTextureParameteri");
  next(tex, pname, g_targeted.count(tex) ? nearest(pname, value) : value);
}
void GLAPIENTRY tex_parameteri(GLenum target, GLenum pname, GLint value) {
  static auto next = real<PFNGLTEXPARAMETERIPROC>("glTexParameteri");
  next(target, pname, target == filter_target() ? nearest(pname, value) : value);
}

void report() {
  std::fprintf(stderr, "pvtc-gl-fault: %s applied %lu times%s%s\n", std::string(g_fault->name).c_str(), g_applied,
               *g_detail ? "; " : "", g_detail);
}

__attribute__((constructor)) void install() {
  const char* name = std::getenv("PVTC_GL_FAULT");
  if (!name || !*name) return;
  for (const Fault& f : catalogue())
    if (f.name == name) g_fault = &f;
  if (!g_fault) {
    std::fprintf(stderr, "pvtc-gl-fault: no fault '%s'; the catalogue:\n", name);
    for (const Fault& f : catalogue())
      std::fprintf(stderr, "  %-18s %s\n", std::string(f.name).c_str(), std::string(f.summary).c_str());
    std::exit(2);
  }
  std::atexit(report);
  const std::string_view n = g_fault->name;
  if (!g_fault->shader.empty()) epoxy_glShaderSource = shader_source;
  if (n == "block-bit" || n == "block-swap" || n == "dxt1-4colour" || n == "astc-block") {
    epoxy_glCompressedTextureSubImage3D = compressed_texture_sub_image_3d;
    epoxy_glCompressedTexSubImage3D = compressed_tex_sub_image_3d;
    epoxy_glCompressedTextureSubImage2D = compressed_texture_sub_image_2d;
    epoxy_glCompressedTexSubImage2D = compressed_tex_sub_image_2d;
    epoxy_glCompressedTexImage3D = compressed_tex_image_3d;
    epoxy_glCompressedTexImage2D = compressed_tex_image_2d;
  }
  if (n == "blend-straight") epoxy_glBlendFunc = blend_func;
  if (n == "transfer-nearest" || n == "trilinear-nearest") {
    epoxy_glCreateTextures = create_textures;
    epoxy_glBindTexture = bind_texture;
    epoxy_glTextureParameteri = texture_parameteri;
    epoxy_glTexParameteri = tex_parameteri;
  }
}

}  // namespace
