// The C++ side of bench/python.py (docs/python.md): the work pvtc.encode() and pvtc.render() do, called on
// the libraries directly, timed per call in the same way (wall clock and process CPU time around the call), so the
// Python module's overhead shows as the ratio of the two in the same run. Prints one JSON object of milliseconds per
// call (ms: wall, cpu_ms: CPU time of the process).
//   python_peer_bench encode INPUT OUTPUT --format F --quality Q --repeat N
//   python_peer_bench render CONTAINER --renderer gl|reference --step S --size WxH --repeat N
#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "container/container.h"
#include "container/write.h"
#include "gpu/slice_renderer.h"
#include "gpu/volume_texture.h"
#include "io/load.h"
#include "reference/renderer.h"
#include "reference/scene.h"
#include "reference/transfer_function.h"

using namespace pvtc;
using clock_type = std::chrono::steady_clock;

namespace {

double ms_since(clock_type::time_point t) {
  return std::chrono::duration<double, std::milli>(clock_type::now() - t).count();
}

// CPU time of the whole process (every thread: TBB's, llvmpipe's), as Python's time.process_time().
double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) * 1e3 + double(ts.tv_nsec) * 1e-6;
}

// What pvtc.render() does for gl and reference: open is outside the loop there too (a Container argument).
std::vector<uint8_t> render(const ContainerReader& reader, const std::string& renderer, uint32_t step, uint32_t w,
                            uint32_t h) {
  const ContainerHeader& hd = reader.header();
  reference::SceneParams p;
  p.width = w;
  p.height = h;
  p.ccc = hd.encoding.ccc;
  p.step = step;
  const reference::TransferFunction tf =
      reference::resolve_transfer_function(std::string(reference::kDefaultTransferFunction));
  const reference::Scene scene = reference::make_scene(hd.extent, hd.spacing, tf, p);
  const uint32_t channel = channel_of_step(hd.format, step);
  const std::vector<uint8_t> payload = reader.read_group(group_of_step(hd.format, step));
  if (renderer == "reference")
    return reference::render_frame(
        scene, reference::frame_volume_group(hd.format, hd.extent, payload, channel, DecodeProfile::Llvmpipe));
  gpu::GlContext ctx;
  gpu::GroupTexture texture(ctx, hd.format, hd.extent);
  gpu::SliceRenderer r(ctx, scene);
  texture.upload(payload);
  return r.render(texture, channel);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The C++ peer of the Python module's benchmark (bench/python.py)"};
  std::string input, output, format = "epvtc", quality = "high", renderer = "gl", size = "256x256";
  uint32_t repeat = 3, step = 1;
  auto* enc = app.add_subcommand("encode", "write_animation() of an input, N times");
  enc->add_option("input", input)->required();
  enc->add_option("output", output)->required();
  enc->add_option("--format", format);
  enc->add_option("--quality", quality);
  enc->add_option("--repeat", repeat);
  auto* ren = app.add_subcommand("render", "one frame of a container, N times");
  ren->add_option("container", input)->required();
  ren->add_option("--renderer", renderer)->check(CLI::IsMember({"gl", "reference"}));
  ren->add_option("--step", step);
  ren->add_option("--size", size);
  ren->add_option("--repeat", repeat);
  app.require_subcommand(1);
  CLI11_PARSE(app, argc, argv);

  std::vector<double> ms, cpu;
  if (enc->parsed()) {
    const Animation anim = io::load_animation(input);  // pvtc.encode() is handed the array: not timed
    EncodeOptions opt;
    opt.format = *parse_format(format);
    opt.quality = *parse_quality(quality);
    for (uint32_t i = 0; i < repeat; ++i) {
      const auto t0 = clock_type::now();
      const double c0 = cpu_ms();
      write_animation(output, anim, opt, Stage1::None);
      cpu.push_back(cpu_ms() - c0);
      ms.push_back(ms_since(t0));
    }
  } else {
    unsigned w = 0, h = 0;
    std::sscanf(size.c_str(), "%ux%u", &w, &h);
    const ContainerReader reader = ContainerReader::open(input);
    for (uint32_t i = 0; i < repeat; ++i) {
      const auto t0 = clock_type::now();
      const double c0 = cpu_ms();
      const std::vector<uint8_t> rgba = render(reader, renderer, step, w, h);
      cpu.push_back(cpu_ms() - c0);
      ms.push_back(ms_since(t0));
      if (rgba.size() != size_t(w) * h * 4) return 1;
    }
  }
  std::printf("%s\n", nlohmann::json{{"ms", ms}, {"cpu_ms", cpu}}.dump().c_str());
  return 0;
}
