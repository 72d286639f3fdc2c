// pvtc encode: any input io::load_animation reads into a container (SPEC §5), groups encoded and
// stage-1 compressed in parallel, written atomically.
#include <cstdio>
#include <sstream>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/import_options.h"
#include "cli/progress_bar.h"
#include "codec/format.h"
#include "codec/profile.h"
#include "container/container.h"
#include "container/header_bytes.h"
#include "container/write.h"
#include "io/animation_stream.h"
#include "io/load.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::string input, output;
  std::string format = "pvtc", quality = "high", profile = "ideal", ccc = "exact", lzo = "none";
  bool even_precision = false;
  // Headerless raw input (io::RawLayout).
  std::string raw_extent, raw_type = "uint8", raw_spacing = "1,1,1";
  uint32_t raw_steps = 1;
  uint64_t raw_header = 0;
  bool raw_big_endian = false;
  ImportOptions import;
};

Extent3 parse_extent(const std::string& s) {
  Extent3 e;
  char x1 = 0, x2 = 0, rest = 0;
  std::istringstream in(s);
  if (!(in >> e.x >> x1 >> e.y >> x2 >> e.z) || x1 != 'x' || x2 != 'x' || (in >> rest))
    throw UsageError("--raw-extent wants XxYxZ (e.g. 128x128x128), not '" + s + "'");
  return e;
}

Spacing3 parse_spacing(const std::string& s) {
  Spacing3 sp;
  char c1 = 0, c2 = 0, rest = 0;
  std::istringstream in(s);
  if (!(in >> sp.x >> c1 >> sp.y >> c2 >> sp.z) || c1 != ',' || c2 != ',' || (in >> rest))
    throw UsageError("--raw-spacing wants X,Y,Z (e.g. 1,1,2.5), not '" + s + "'");
  return sp;
}

VoxelType parse_voxel_type(const std::string& s) {
  for (VoxelType t : {VoxelType::U8, VoxelType::I16, VoxelType::U16, VoxelType::F32, VoxelType::F64})
    if (to_string(t) == s) return t;
  throw UsageError("--raw-type must be uint8, int16, uint16, float32 or float64, not '" + s + "'");
}

EncodeOptions encode_options(const Args& a) {
  EncodeOptions o;
  auto format = parse_format(a.format);
  if (!format) throw UsageError("-f must be raw, pvtc or epvtc, not '" + a.format + "'");
  o.format = *format;
  auto quality = parse_quality(a.quality);
  if (!quality) throw UsageError("--quality must be fast, high or max, not '" + a.quality + "'");
  o.quality = *quality;
  auto profile = parse_profile(a.profile);
  if (!profile) throw UsageError("--profile must be one of " + profile_names() + ", not '" + a.profile + "'");
  o.profile = *profile;
  auto ccc = parse_ccc(a.ccc);
  if (!ccc) throw UsageError("--ccc must be exact or thesis, not '" + a.ccc + "'");
  o.ccc = *ccc;
  o.even_precision = a.even_precision;
  return o;
}

int run(const Args& a, bool raw_given) {
  EncodeOptions opt = encode_options(a);
  auto stage1 = parse_stage1(a.lzo);
  if (!stage1) throw UsageError("--lzo must be none, fast or best, not '" + a.lzo + "'");
  std::error_code ec;
  if (std::filesystem::equivalent(a.input, a.output, ec))
    throw UsageError("the output " + a.output + " is the input itself; choose another name");

  io::LoadOptions load;
  load.progress = terminal_progress();
  if (raw_given) {
    io::RawLayout raw;
    if (a.raw_extent.empty()) throw UsageError("a raw input needs --raw-extent XxYxZ");
    raw.extent = parse_extent(a.raw_extent);
    raw.type = parse_voxel_type(a.raw_type);
    raw.steps = a.raw_steps;
    raw.spacing = parse_spacing(a.raw_spacing);
    raw.header_bytes = a.raw_header;
    raw.big_endian = a.raw_big_endian;
    load.raw = raw;
  }
  apply_import_options(a.import, load);
  // Streamed: the steps are read (after the range pass) as the groups that need them are encoded.
  io::AnimationStream stream = io::AnimationStream::open(a.input, load);
  if (stream.step_count() == 0) throw FileError(a.input, "holds no time steps");
  StepSource source{stream.extent(), stream.spacing(), stream.range(), stream.step_count(),
                    [&](uint32_t t) { return stream.step(t); }};

  // An input whose values the container cannot hold (say a NaN spacing) is the input's fault, not a bug.
  if (std::string problem = container_layout::header_problem(header_for(source, opt, *stage1)); !problem.empty())
    throw FileError(a.input, "cannot be stored in a container: " + problem);
  write_stream(a.output, source, opt, *stage1, terminal_progress());
  ContainerReader written = ContainerReader::open(a.output);
  double raw_bytes = double(source.extent.voxels()) * source.steps;
  std::printf("%s: %s %s, %u steps in %u groups, stage 1 %s, %llu bytes (%.2f:1 against 8-bit voxels)\n",
              a.output.c_str(), std::string(to_string(opt.format)).c_str(), source.extent.to_string().c_str(),
              source.steps, written.group_count(), std::string(to_string(*stage1)).c_str(),
              (unsigned long long)written.file_size(), raw_bytes / double(written.file_size()));
  std::printf("  range %.6g .. %.6g (%s)\n", source.range.min, source.range.max,
              std::string(io::to_string(stream.range_source())).c_str());
  io::LoadReport report;
  report.fill = stream.fill();
  print_fill(report, load);
  return kOk;
}

std::function<int()> setup(CLI::App& app) {
  auto a = std::make_shared<Args>();
  app.add_option("input", a->input,
                 "Input animation: raw, NRRD, NIfTI, NetCDF, HDF5, OpenVDB (a file or a sequence), DICOM (a "
                 "file or a series), a numbered sequence or a container (docs/importers.md)")
      ->required();
  app.add_option("-o,--output", a->output, "Output container (.pvtc)")->required();
  app.add_option("-f,--format", a->format, "Payload format: raw, pvtc or epvtc")->capture_default_str();
  app.add_option("--quality", a->quality, "Encoder effort: fast, high or max")->capture_default_str();
  app.add_option("--profile", a->profile, "Decode profile the encoder optimises for (see 'pvtc formats')")
      ->capture_default_str();
  app.add_option("--ccc", a->ccc, "E-PVTC correction formula: exact or thesis (SPEC §4)")->capture_default_str();
  app.add_flag("--even-precision", a->even_precision, "Even out the 5/6/5-bit precision of the three steps");
  app.add_option("--lzo", a->lzo, "Stage-1 compression of each group: none, fast (LZO1X-1) or best (LZO1X-999)")
      ->capture_default_str();
  add_import_options(app, a->import);
  auto* raw = app.add_option_group("raw input", "For headerless raw files");
  std::vector<CLI::Option*> raw_options;
  raw_options.push_back(raw->add_option("--raw-extent", a->raw_extent, "Volume size XxYxZ"));
  raw_options.push_back(raw->add_option("--raw-type", a->raw_type, "Voxel type: uint8, int16, uint16, float32, float64")
                            ->capture_default_str());
  raw_options.push_back(raw->add_option("--raw-steps", a->raw_steps, "Time steps in the file")->capture_default_str());
  raw_options.push_back(raw->add_option("--raw-spacing", a->raw_spacing, "Voxel spacing X,Y,Z")->capture_default_str());
  raw_options.push_back(
      raw->add_option("--raw-header-bytes", a->raw_header, "Bytes to skip at the start")->capture_default_str());
  raw_options.push_back(raw->add_flag("--raw-big-endian", a->raw_big_endian, "Multi-byte voxels are big-endian"));
  return [a, raw_options] {
    bool raw_given = false;
    for (auto* o : raw_options) raw_given = raw_given || o->count() > 0;
    return run(*a, raw_given);
  };
}

PVTC_COMMAND(encode, "encode", "Encode an animation into a container (raw, PVTC or E-PVTC, optional LZO)", setup);

}  // namespace
}  // namespace pvtc::cli
