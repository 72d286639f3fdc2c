#include "conform/repro.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "conform/diagnosis.h"
#include "io/load.h"
#include "reference/scene.h"
#include "reference/transfer_function.h"
#include "util/atomic_file.h"
#include "util/error.h"
#include "util/text_file.h"

namespace pvtc::conform {
namespace {

using json = nlohmann::ordered_json;

// The fetches repro.c checks: those outside the D3D11-minimum bounds (a driver with any correct filter
// arithmetic passes), else every differing one against the row's exact value (only that row's drivers
// pass; the README says so). At most 64.
struct ReproFetches {
  std::vector<FetchValues> fetches;
  bool bounds = true;
};

ReproFetches repro_fetches(const ReduceResult& r) {
  ReproFetches f;
  for (const FetchValues& v : r.fetches)
    if (v.outside_bounds() && f.fetches.size() < 64) f.fetches.push_back(v);
  if (f.fetches.empty()) {
    f.bounds = false;
    for (const FetchValues& v : r.fetches)
      if (f.fetches.size() < 64) f.fetches.push_back(v);
  }
  return f;
}

bool is_preset(const std::string& tf) {
  const auto names = reference::transfer_preset_names();
  return std::find(names.begin(), names.end(), tf) != names.end();
}

// The transfer function as the folder names it: a preset, or the copy beside the data.
std::string tf_word(const FrameCase& c) { return is_preset(c.tf) ? c.tf : "tf.json"; }

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// `pvtc render` of the reduced case: on the driver, and with the reference (for a known defect: the row
// without it, what the driver should have drawn).
std::vector<std::string> render_commands(const ReduceResult& r, const ReproContext& ctx) {
  const FrameCase& c = r.reduced;
  std::string scene = " --step " + std::to_string(c.render_steps.front()) + " --rotate " + number(c.rotate[0]) + " " +
                      number(c.rotate[1]) + " " + number(c.rotate[2]) + " --scale " + number(c.scale) + " --size " +
                      std::to_string(c.width) + "x" + std::to_string(c.height) +
                      (c.region[2] ? " --region " + std::to_string(c.region[0]) + "," + std::to_string(c.region[1]) +
                                         "," + std::to_string(c.region[2]) + "," + std::to_string(c.region[3])
                                   : std::string()) +
                      " --slices " + std::to_string(c.slice_count()) + " --tf " + tf_word(c) + " --layers " +
                      std::string(reference::to_string(c.layers)) + " --ccc " + std::string(to_string(c.ccc));
  const std::string driver = " --driver " + ctx.driver_option;
  std::vector<std::string> out;
  out.push_back("pvtc render case.pvtc --renderer gl" + driver + scene + " -o driver.png");
  out.push_back(
      "pvtc render case.pvtc --renderer reference" + driver + " --reference-model " + std::string(r.model.name) +
      (r.symptom.verdict == CaseVerdict::KnownDefect ? " --without-defects" : "") + scene + " -o expected.png");
  out.push_back("pvtc compare expected.png driver.png");
  return out;
}

std::string suite_json(const ReduceResult& r, const ReproContext& ctx) {
  const FrameCase& c = r.reduced;
  json cs{{"name", "reduced"},
          {"description", "pvtc reduce of " + ctx.suite + " case " + ctx.case_name + ": " + r.symptom.to_string()},
          {"data", "data.nrrd"},
          {"render_steps", c.render_steps},
          {"format", std::string(to_string(c.format))},
          {"quality", std::string(to_string(c.quality))},
          {"encode_profile", std::string(to_string(c.encode_profile))},
          {"ccc", std::string(to_string(c.ccc))},
          {"rotate", c.rotate},
          {"scale", c.scale},
          {"slices", c.slice_count()},
          {"image", {c.width, c.height}},
          {"tf", tf_word(c)},
          {"framebuffer", std::string(reference::to_string(c.framebuffer))},
          {"layers", std::string(reference::to_string(c.layers))},
          {"expect", std::string(to_string(c.expect))},
          {"tolerance_lsb", c.tolerance_lsb}};
  if (c.reference_profile) cs["reference_profile"] = std::string(to_string(*c.reference_profile));
  if (c.region[2]) cs["region"] = c.region;
  json j{{"name", "reduced"},
         {"description", "The reproducer pvtc reduce wrote for " + ctx.suite + " case " + ctx.case_name + " on " +
                             ctx.driver + " (README.md)."},
         {"cases", json::array({cs})}};
  return j.dump(2) + "\n";
}

std::string rgba(const std::array<uint8_t, 4>& t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%3d %3d %3d %3d", t[0], t[1], t[2], t[3]);
  return buf;
}

std::string taps_text(const FetchValues& f) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "x %d-%d, y %d-%d, z %d-%d", f.taps[0][0], f.taps[1][0], f.taps[0][1], f.taps[2][1],
                f.taps[0][2], f.taps[4][2]);
  return buf;
}

std::string pixels_text(const ReduceResult& r) {
  std::ostringstream o;
  o << "# The differing pixels of the reduced frame (image coordinates of the drawn region, row 0 at the top):\n"
       "# RGBA expected (the\n"
       "# reference under driver model "
    << r.model.without(r.symptom.defects).describe() << ") and actual (the driver).\n";
  o << "#   x   y   expected RGBA      actual RGBA\n";
  for (const PixelValues& p : r.pixels) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%5u %3u   %s    %s\n", p.x, p.y, rgba(p.expected).c_str(), rgba(p.actual).c_str());
    o << buf;
  }
  if (!r.fetches.empty()) {
    o << "\n# The texture fetches behind them (textureLod on the R8 3D texture, the shader's own coordinate):\n"
         "# pixel, slice, coordinate (s, t, r), taps, the driver's value, the model's value without the defect,\n"
         "# and the range the D3D11 minimum filter precision allows (8-bit, after the output conversion).\n";
    for (const FetchValues& f : r.fetches) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "%5u %3u  slice %3u  (%.9g, %.9g, %.9g)  %s  driver %3d  model %3d  allowed %d..%d%s\n", f.x, f.y,
                    f.slice, double(f.coordinate[0]), double(f.coordinate[1]), double(f.coordinate[2]),
                    taps_text(f).c_str(), f.actual, f.expected, f.low, f.high, f.outside_bounds() ? "  OUTSIDE" : "");
      o << buf;
    }
  }
  return o.str();
}

std::string hex_float(float v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%af", double(v));
  return buf;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

// The sample reproducer: one fragment per fetch, each calling textureLod at the fetch's exact coordinate.
const char* kReproTemplate = R"repro(/* repro.c: {{TITLE}}
 *
 * Written by `pvtc reduce` ({{ORIGIN}}). It needs EGL with Mesa's surfaceless platform and OpenGL 3.3 core,
 * nothing else: `make && ./repro` builds and runs it; GALLIUM_DRIVER=softpipe or =llvmpipe picks Mesa's
 * software driver. It samples one R8 GL_TEXTURE_3D ({{W}}x{{H}}x{{D}} texels, GL_LINEAR, CLAMP_TO_EDGE, level 0)
 * with textureLod at {{N}} coordinates, one fragment each, and reads the results back from an RGBA8
 * framebuffer. {{CHECK}}
 * Exit status: 0 PASS, 1 FAIL, 2 the GL set-up failed.
 */
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>
#include <stdio.h>
#include <string.h>

enum { W = {{W}}, H = {{H}}, D = {{D}}, N = {{N}} };

/* The texels, x fastest, then y, then z. */
static const unsigned char texels[W * H * D] = {
{{TEXELS}}};

/* Each fetch: the coordinate (exact floats), the texels its eight taps name (x0-x1, y0-y1, z0-z1), the
 * 8-bit range a correct driver may return ({{RANGE}}), and the value of {{MODEL}}. */
static const float coordinate[N][3] = {
{{COORDS}}};
static const char* taps[N] = {
{{TAPS}}};
static const int low[N] = {{{LOW}}};
static const int high[N] = {{{HIGH}}};
static const int model[N] = {{{MODEL_VALUES}}};

static const char* vertex_source =
    "#version 330 core\n"
    "void main() {\n"
    "  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));\n"
    "  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);\n"
    "}\n";
static const char* fragment_source =
    "#version 330 core\n"
    "uniform sampler3D u_texture;\n"
    "uniform vec3 u_coordinate[{{N}}];\n"
    "out vec4 o_color;\n"
    "void main() {\n"
    "  o_color = vec4(textureLod(u_texture, u_coordinate[int(gl_FragCoord.x)], 0.0).r, 0.0, 0.0, 1.0);\n"
    "}\n";

static int setup_failed(const char* what) {
  fprintf(stderr, "repro: %s\n", what);
  return 2;
}

static GLuint shader(GLenum type, const char* source) {
  GLuint s = glCreateShader(type);
  GLint ok = 0;
  glShaderSource(s, 1, &source, NULL);
  glCompileShader(s);
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, NULL, log);
    fprintf(stderr, "repro: shader: %s\n", log);
    return 0;
  }
  return s;
}

int main(void) {
  PFNEGLGETPLATFORMDISPLAYEXTPROC get_display =
      (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
  if (!get_display) return setup_failed("no eglGetPlatformDisplayEXT");
  EGLDisplay display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, NULL, NULL))
    return setup_failed("no EGL display on Mesa's surfaceless platform");
  if (!eglBindAPI(EGL_OPENGL_API)) return setup_failed("eglBindAPI(EGL_OPENGL_API) failed");
  /* No surface is drawn to: no config is needed where EGL_KHR_no_config_context allows it. */
  EGLConfig config = EGL_NO_CONFIG_KHR;
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  if (!extensions || !strstr(extensions, "EGL_KHR_no_config_context")) {
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint configs = 0;
    if (!eglChooseConfig(display, config_attributes, &config, 1, &configs) || configs < 1)
      return setup_failed("no EGL config for OpenGL");
  }
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                       EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attributes);
  if (context == EGL_NO_CONTEXT) return setup_failed("no OpenGL 3.3 core context");
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
    return setup_failed("eglMakeCurrent without a surface failed");
  printf("renderer: %s, OpenGL %s\n", (const char*)glGetString(GL_RENDERER), (const char*)glGetString(GL_VERSION));

  GLuint texture;
  glGenTextures(1, &texture);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_3D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage3D(GL_TEXTURE_3D, 0, GL_R8, W, H, D, 0, GL_RED, GL_UNSIGNED_BYTE, texels);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, 0);

  GLuint colour, framebuffer, vertex_array;
  glGenRenderbuffers(1, &colour);
  glBindRenderbuffer(GL_RENDERBUFFER, colour);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, N, 1);
  glGenFramebuffers(1, &framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return setup_failed("the RGBA8 framebuffer is not complete");
  glGenVertexArrays(1, &vertex_array);
  glBindVertexArray(vertex_array);

  GLuint vs = shader(GL_VERTEX_SHADER, vertex_source), fs = shader(GL_FRAGMENT_SHADER, fragment_source);
  if (!vs || !fs) return setup_failed("a shader did not compile");
  GLuint program = glCreateProgram();
  GLint linked = 0;
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (!linked) return setup_failed("the program did not link");
  glUseProgram(program);
  glUniform1i(glGetUniformLocation(program, "u_texture"), 0);
  glUniform3fv(glGetUniformLocation(program, "u_coordinate"), N, &coordinate[0][0]);

  unsigned char result[N * 4];
  glViewport(0, 0, N, 1);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glReadPixels(0, 0, N, 1, GL_RGBA, GL_UNSIGNED_BYTE, result);
  if (glGetError() != GL_NO_ERROR) return setup_failed("a GL call failed");

  int failed = 0;
  printf("%-44s %-28s %6s %9s %6s\n", "coordinate (s, t, r)", "taps", "result", "allowed", "model");
  for (int i = 0; i < N; ++i) {
    const int got = result[i * 4];
    const int bad = got < low[i] || got > high[i];
    char at[64], range[16];
    snprintf(at, sizeof at, "(%.9g, %.9g, %.9g)", coordinate[i][0], coordinate[i][1], coordinate[i][2]);
    snprintf(range, sizeof range, "%d..%d", low[i], high[i]);
    printf("%-44s %-28s %6d %9s %6d%s\n", at, taps[i], got, range, model[i], bad ? "  FAIL" : "");
    failed += bad;
  }
  printf("%s: %d of %d fetches outside the allowed values\n", failed ? "FAIL" : "PASS", failed, N);
  return failed ? 1 : 0;
}
)repro";

std::string write_list(size_t n, size_t per_line, const std::function<std::string(size_t)>& item) {
  std::string s;
  for (size_t i = 0; i < n; ++i)
    s += (i % per_line == 0 ? "    " : " ") + item(i) + "," + (i % per_line == per_line - 1 || i + 1 == n ? "\n" : "");
  return s;
}

void write_text(const std::filesystem::path& p, const std::string& s) {
  write_file_atomic(p, {reinterpret_cast<const uint8_t*>(s.data()), s.size()});
}

}  // namespace

std::string repro_c(const ReduceResult& r, const ReproContext& ctx) {
  if (r.fetches.empty() || r.reduced.format != Format::Raw || !r.reduced.animation) return "";
  const ReproFetches f = repro_fetches(r);
  const Animation& a = *r.reduced.animation;
  const auto& texels = a.step(r.reduced.render_steps.front());
  std::string s = kReproTemplate;
  const std::string title =
      r.symptom.verdict == CaseVerdict::KnownDefect
          ? "known defect " + r.symptom.defects.names() + " of " + ctx.driver_option + " at the " +
                std::string(reference::to_string(r.symptom.stage)) + " stage"
          : "a " + std::string(reference::to_string(r.symptom.stage)) + "-stage failure on " + ctx.driver_option;
  replace_all(s, "{{TITLE}}", title);
  replace_all(s, "{{ORIGIN}}", ctx.suite + " case " + ctx.case_name + " on " + ctx.driver);
  replace_all(s, "{{W}}", std::to_string(a.extent.x));
  replace_all(s, "{{H}}", std::to_string(a.extent.y));
  replace_all(s, "{{D}}", std::to_string(a.extent.z));
  replace_all(s, "{{N}}", std::to_string(f.fetches.size()));
  const reference::DriverModel clean = r.model.without(r.symptom.defects);
  replace_all(s, "{{CHECK}}",
              f.bounds ? "PASS when every result lies within the values a filter of the D3D11 minimum precision\n"
                         " * (8 sub-texel bits, 2 LSB) can return; any correct driver passes."
                       : "PASS when every result equals the value of driver model " + std::string(clean.name) +
                             "\n * exactly (no fetch is outside the D3D11 bounds: only drivers of that row pass).");
  replace_all(s, "{{RANGE}}", f.bounds ? "D3D11 minimum precision" : "the row's exact value");
  replace_all(s, "{{MODEL}}", "driver model " + clean.describe() + " (for comparison)");
  replace_all(s, "{{TEXELS}}", write_list(texels.size(), 16, [&](size_t i) { return std::to_string(texels[i]); }));
  replace_all(s, "{{COORDS}}", write_list(f.fetches.size(), 1, [&](size_t i) {
                const auto& c = f.fetches[i].coordinate;
                return "{" + hex_float(c[0]) + ", " + hex_float(c[1]) + ", " + hex_float(c[2]) + "}";
              }));
  replace_all(s, "{{TAPS}}",
              write_list(f.fetches.size(), 1, [&](size_t i) { return "\"" + taps_text(f.fetches[i]) + "\""; }));
  const auto ints = [&](auto field) {
    std::string out;
    for (size_t i = 0; i < f.fetches.size(); ++i) out += (i ? ", " : "") + std::to_string(field(f.fetches[i]));
    return out;
  };
  replace_all(s, "{{LOW}}", ints([&](const FetchValues& v) { return f.bounds ? int(v.low) : int(v.expected); }));
  replace_all(s, "{{HIGH}}", ints([&](const FetchValues& v) { return f.bounds ? int(v.high) : int(v.expected); }));
  replace_all(s, "{{MODEL_VALUES}}", ints([](const FetchValues& v) { return int(v.expected); }));
  return s;
}

std::vector<std::string> write_reproducer(const std::filesystem::path& dir, const ReduceResult& r,
                                          const ReproContext& ctx) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw FileError(dir, "cannot create the directory: " + ec.message());
  std::vector<std::string> files;
  const FrameCase& c = r.reduced;
  const Animation& a = *c.animation;
  io::save_nrrd(dir / "data.nrrd", a);
  files.push_back("data.nrrd");
  write_case_container(dir / "case.pvtc", c, a, encode_case(c, a));
  files.push_back("case.pvtc");
  if (!is_preset(c.tf)) {
    write_text(dir / "tf.json", read_text_file(c.tf, "the transfer function file"));
    files.push_back("tf.json");
  }
  write_text(dir / "suite.json", suite_json(r, ctx));
  files.push_back("suite.json");
  write_text(dir / "pixels.txt", pixels_text(r));
  files.push_back("pixels.txt");
  const std::string program = repro_c(r, ctx);
  if (!program.empty()) {
    write_text(dir / "repro.c", program);
    write_text(dir / "Makefile",
               "# Builds repro.c (EGL and OpenGL only; Debian: libegl-dev libgl-dev libopengl-dev).\n"
               "CFLAGS ?= -O1 -g -Wall\n\nrepro: repro.c\n\t$(CC) $(CFLAGS) -o $@ repro.c -lEGL -lOpenGL\n\n"
               "clean:\n\trm -f repro\n\n.PHONY: clean\n");
    files.push_back("repro.c");
    files.push_back("Makefile");
  }
  // README.md
  const std::vector<std::string> commands = render_commands(r, ctx);
  std::ostringstream o;
  o << "# Reproducer: " << r.symptom.to_string() << "\n\n";
  o << "Reduced by `pvtc reduce` from " << ctx.suite << " case `" << ctx.case_name << "` on " << ctx.driver
    << ", under driver model " << r.model.describe() << ".\n\n";
  o << "| | original | reduced |\n|---|---|---|\n";
  o << "| volume | " << r.original.size.to_string() << " (" << r.original.size.voxels() << " voxels) | "
    << c.size.to_string() << " (" << c.size.voxels() << " voxels) |\n";
  o << "| steps | " << r.original.steps << ", rendered " << r.original.render_steps.size() << " | " << a.step_count()
    << ", rendered 1 |\n";
  const uint32_t pixels = c.drawn_width() * c.drawn_height();
  o << "| pixels drawn | " << r.original.width << "x" << r.original.height << " | " << pixels << " ("
    << (c.region[2] ? std::to_string(c.region[2]) + "x" + std::to_string(c.region[3]) + " at " +
                          std::to_string(c.region[0]) + "," + std::to_string(c.region[1]) + " of a " +
                          std::to_string(c.width) + "x" + std::to_string(c.height) + " view"
                    : std::to_string(c.width) + "x" + std::to_string(c.height))
    << ") |\n";
  o << "| slices | " << r.original.slice_count() << " | " << c.slice_count() << " |\n";
  char rot[256];
  std::snprintf(rot, sizeof rot, "(%g, %g, %g), scale %g | (%g, %g, %g), scale %g", r.original.rotate[0],
                r.original.rotate[1], r.original.rotate[2], r.original.scale, c.rotate[0], c.rotate[1], c.rotate[2],
                c.scale);
  o << "| view | " << rot << " |\n\n";
  char took[128];
  std::snprintf(took, sizeof took, "%u runs on the driver, %.1f s", r.runs, r.seconds);
  o << "The reduction took " << took << "; " << r.pixels.size() << " pixels of the reduced frame differ"
    << (r.fetches.empty() ? "" : ", through " + std::to_string(r.fetches.size()) + " texture fetches") << ".\n\n";
  r.symptom.defects.for_each([&](const reference::DriverDefect& d) {
    o << "## The defect\n\n**" << d.name << "** (" << d.driver << ", " << d.measured_on << "): " << d.summary
      << ".\n\n- Cause: " << d.cause << ".\n- Model (pvtc): " << d.model << ".\n- Evidence: " << d.evidence << ".\n\n";
  });
  if (!program.empty()) {
    const ReproFetches f = repro_fetches(r);
    o << "## The standalone program\n\n`repro.c` uses EGL and OpenGL only. It samples the reduced "
      << a.extent.to_string() << " R8 3D texture at the " << f.fetches.size()
      << " fetches that differ and exits 1 on FAIL, 0 on PASS ("
      << (f.bounds ? "PASS: every result within the D3D11 minimum filter precision, so any correct driver passes"
                   : "PASS: every result equal to the driver row's exact value; no fetch is outside the D3D11 "
                     "bounds, so only that row's drivers pass")
      << "):\n\n```sh\nmake\nGALLIUM_DRIVER=" << ctx.driver_option
      << " ./repro      # FAIL, exit 1\nGALLIUM_DRIVER=llvmpipe ./repro      # another driver: PASS, exit 0\n```\n\n";
  } else {
    o << "## No standalone program\n\nA `" << reference::to_string(r.symptom.stage)
      << "`-stage finding in this format is not one a plain GL program samples directly (repro.c is written for "
         "filter-stage findings on 3D textures); the commands below and `suite.json` reproduce it through pvtc. "
         "A seeded fault of tests/fault lives in pvtc's own GL calls (an LD_PRELOAD shim over libepoxy), which a "
         "standalone program does not make.\n\n";
  }
  o << "## Through pvtc\n\n```sh\n";
  for (const std::string& cmd : commands) o << cmd << "\n";
  o << "pvtc conform --suite suite.json --driver " << ctx.driver_option
    << "   # the reduced case: " << r.symptom.to_string() << "\n```\n\n";
  o << "`data.nrrd` holds the reduced case's 8-bit voxels, `case.pvtc` the container the case encodes from them ("
    << to_string(c.format) << "), `pixels.txt` the expected and actual value of every differing pixel"
    << (r.fetches.empty() ? "" : " and the texture fetches behind them") << ".\n\n";
  o << "## Steps kept\n\n";
  for (const std::string& s : r.steps) o << "- " << s << "\n";
  if (!r.symptom.defects.empty() || !program.empty()) {
    o << "\n## For the bug report\n\n";
    r.symptom.defects.for_each([&](const reference::DriverDefect& d) {
      o << "> " << d.driver << " (" << d.measured_on << "): " << d.summary << ". `repro.c` (attached, EGL and "
        << "OpenGL 3.3 only) shows it on a " << a.extent.to_string()
        << " texture: " << (program.empty() ? "" : "`GALLIUM_DRIVER=" + ctx.driver_option + " ./repro` prints FAIL, ")
        << "llvmpipe "
        << "passes. Likely cause: " << d.cause << ".\n";
    });
  }
  write_text(dir / "README.md", o.str());
  files.push_back("README.md");
  return files;
}

}  // namespace pvtc::conform
