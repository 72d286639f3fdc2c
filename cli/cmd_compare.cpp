// pvtc compare A B: image comparison in the manner of idiff (SPEC §9, docs/compare.md): a fixed report or
// JSON, optional heat map, error mask and block map images, and the exit status of the verdict
// (0 PASS, 1 WARNING, 2 FAILURE, 3 size mismatch, 4 file error, 64 usage).
#include <cstdio>
#include <memory>
#include <string>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/progress_bar.h"
#include "compare/error_maps.h"
#include "compare/image_io.h"
#include "compare/metrics.h"
#include "compare/report.h"

namespace pvtc::cli {
namespace {

using namespace pvtc::compare;

struct Options {
  std::string a, b;
  Thresholds t;
  std::string diff, mask, blockmap;
  int block = 4;
  std::string block_metric = "max";
  int worst = 5;
  bool json = false;
};

int size_mismatch(const Options& o, const ImageInfo& a, const ImageInfo& b) {
  if (o.json) {
    std::printf("%s\n", size_mismatch_json(a, b).c_str());
  } else {
    std::printf("Comparing \"%s\" and \"%s\"\n", a.path.c_str(), b.path.c_str());
    std::printf("  Images differ in size: %d x %d, %d channels vs %d x %d, %d channels\nFAILURE\n", a.width, a.height,
                a.channels, b.width, b.height, b.channels);
  }
  return kSizeMismatch;
}

int run(const Options& o) {
  const Image a = read_image(o.a);
  const Image b = read_image(o.b);
  ReportInput r;
  r.a = describe(o.a, a);
  r.b = describe(o.b, b);
  if (!a.view().same_size(b.view())) return size_mismatch(o, r.a, r.b);

  r.metrics = compare_images(a, b, o.t, terminal_progress());
  r.block = o.block;
  const BlockErrors blocks = block_errors(a, b, o.block);
  r.worst_blocks = worst_blocks(blocks, size_t(o.worst));

  // The images first, so that a failed write (exit 4) comes before any verdict is printed.
  if (!o.diff.empty()) write_image(o.diff, heat_map(a, b));
  if (!o.mask.empty()) write_image(o.mask, error_mask(a, b, o.t.fail));
  if (!o.blockmap.empty())
    write_image(o.blockmap, block_map(blocks, a.width(), a.height(),
                                      o.block_metric == "rmse" ? BlockMetric::rmse : BlockMetric::max));

  if (o.json)
    std::printf("%s\n", json_report(r, o.t).c_str());
  else
    std::fputs(text_report(r).c_str(), stdout);
  switch (r.metrics.verdict) {
    case Verdict::pass:
      return kOk;
    case Verdict::warning:
      return kWarning;
    case Verdict::failure:
      return kFailure;
  }
  return kFailure;
}

std::function<int()> setup(CLI::App& app) {
  auto o = std::make_shared<Options>();
  // An error in LSB: a number >= 0 or inf (NaN would silently pass every comparison).
  const CLI::Validator lsb(
      [](std::string& s) -> std::string {
        double v = 0;
        return CLI::detail::lexical_cast(s, v) && v >= 0 ? std::string() : "must be a number >= 0 (LSB), or inf";
      },
      "LSB");
  app.description(
      "Compare two images (PNG 8/16-bit, EXR half/float, any format OpenImageIO reads) like idiff: mean error, "
      "RMS, PSNR, SSIM, max error, pixels over the warn and fail thresholds, then PASS, WARNING or FAILURE.\n"
      "Errors are in 1/255 of full scale (8-bit LSB) whatever the sample type. A pixel is over a threshold when "
      "any channel's absolute difference is strictly above it. FAILURE: more than failpercent % of pixels over "
      "--fail, or any error above --hardfail; else WARNING: the same with the warn options; else PASS.\n"
      "Exit status: 0 PASS, 1 WARNING, 2 FAILURE, 3 size mismatch, 4 file error, 64 usage.");
  app.add_option("A", o->a, "First image (the reference)")->required();
  app.add_option("B", o->b, "Second image")->required();
  app.add_option("--fail", o->t.fail, "Failure threshold per sample, in LSB")
      ->capture_default_str()
      ->check(lsb)
      ->group("Thresholds");
  app.add_option("--failpercent", o->t.fail_percent, "Percentage of pixels allowed over --fail")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0))
      ->group("Thresholds");
  app.add_option("--hardfail", o->t.hard_fail, "Fail if any one sample's error exceeds this, in LSB")
      ->capture_default_str()
      ->check(lsb)
      ->group("Thresholds");
  app.add_option("--warn", o->t.warn, "Warning threshold per sample, in LSB")
      ->capture_default_str()
      ->check(lsb)
      ->group("Thresholds");
  app.add_option("--warnpercent", o->t.warn_percent, "Percentage of pixels allowed over --warn")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0))
      ->group("Thresholds");
  app.add_option("--hardwarn", o->t.hard_warn, "Warn if any one sample's error exceeds this, in LSB")
      ->capture_default_str()
      ->check(lsb)
      ->group("Thresholds");
  app.add_option("--diff", o->diff,
                 "Write a heat map of each pixel's largest channel error (RGB 8-bit): 0 black, <=1 blue, <=2 cyan, "
                 "<=4 green, <=8 yellow, <=16 orange, <=32 red, above white")
      ->group("Images");
  app.add_option("--mask", o->mask, "Write an error mask: green where within --fail, red where over it")
      ->group("Images");
  app.add_option("--blockmap", o->blockmap,
                 "Write a block error map: each block filled with the heat-map colour of its error")
      ->group("Images");
  app.add_option("--block", o->block, "Block size in pixels (block map and worst blocks)")
      ->capture_default_str()
      ->check(CLI::Range(1, 65536))
      ->group("Images");
  app.add_option("--block-metric", o->block_metric, "Block map colour by the block's max or RMS error")
      ->capture_default_str()
      ->check(CLI::IsMember({"max", "rmse"}))
      ->group("Images");
  app.add_option("--worst", o->worst, "Number of worst blocks to list")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000));
  app.add_flag("--json", o->json, "Print the report as JSON (the same fields) instead of text");
  return [o] { return run(*o); };
}

PVTC_COMMAND(compare, "compare", "Compare two images like idiff: metrics, thresholds, heat and block maps", setup);

}  // namespace
}  // namespace pvtc::cli
