// pvtc encode: any input io::load_animation reads into a container (SPEC §5), groups encoded and
// stage-1 compressed in parallel, written atomically.
#include <cstdio>
#include <optional>

#include "cli/command.h"
#include "cli/exit_status.h"
#include "cli/import_options.h"
#include "cli/progress_bar.h"
#include "codec/astc_footprints.h"
#include "codec/format.h"
#include "codec/profile.h"
#include "container/container.h"
#include "container/header_bytes.h"
#include "container/part.h"
#include "container/write.h"
#include "io/animation_stream.h"
#include "io/load.h"
#include "request/encode_request.h"
#include "request/raw_request.h"
#include "util/error.h"

namespace pvtc::cli {
namespace {

struct Args {
  std::string input, output;
  std::string part;  // "K/N": one part of the groups, into a part file for pvtc merge
  request::EncodeRequest encode;
  request::RawRequest raw;  // headerless raw input (io::RawLayout)
  ImportOptions import;
};

int run(const Args& a, bool raw_given, bool astc_given) {
  const EncodeOptions opt = request::encode_options(a.encode);
  if (astc_given && !is_astc(opt.format))
    throw UsageError("--footprint and --group-steps apply to -f astc only, not -f " + a.encode.format);
  const Stage1 stage1 = request::stage1(a.encode);
  std::error_code ec;
  if (std::filesystem::equivalent(a.input, a.output, ec))
    throw UsageError("the output " + a.output + " is the input itself; choose another name");
  std::optional<PartSpec> part;
  if (!a.part.empty() && !(part = parse_part(a.part)))
    throw UsageError("--part wants K/N with 1 <= K <= N (e.g. 2/8), not '" + a.part + "'");

  io::LoadOptions load;
  load.progress = terminal_progress();
  if (raw_given) load.raw = request::raw_layout(a.raw);
  apply_import_options(a.import, load);
  // Streamed: the steps are read (after the range pass) as the groups that need them are encoded.
  io::AnimationStream stream = io::AnimationStream::open(a.input, load);
  if (stream.step_count() == 0) throw FileError(a.input, "holds no time steps");
  StepSource source{stream.extent(), stream.spacing(), stream.range(), stream.step_count(),
                    [&](uint32_t t) { return stream.step(t); }};

  // An input whose values the container cannot hold (say a NaN spacing) is the input's fault, not a bug.
  if (std::string problem = container_layout::header_problem(header_for(source, opt, stage1)); !problem.empty())
    throw FileError(a.input, "cannot be stored in a container: " + problem);
  if (part) {
    write_part(a.output, source, opt, stage1, *part, stream.input_id(), terminal_progress());
    const auto [first, end] = part_groups(container_layout::groups_for(opt.format, source.steps), *part);
    std::printf("%s: part %u of %u, groups %u..%u of %llu (%s %s, %u steps); join the parts with pvtc merge\n",
                a.output.c_str(), part->part, part->parts, first, end,
                (unsigned long long)container_layout::groups_for(opt.format, source.steps),
                std::string(to_string(opt.format)).c_str(), source.extent.to_string().c_str(), source.steps);
    std::printf("  range %.6g .. %.6g (%s)\n", source.range.min, source.range.max,
                std::string(io::to_string(stream.range_source())).c_str());
    return kOk;
  }
  write_stream(a.output, source, opt, stage1, terminal_progress());
  ContainerReader written = ContainerReader::open(a.output);
  double raw_bytes = double(source.extent.voxels()) * source.steps;
  std::printf("%s: %s %s, %u steps in %u groups, stage 1 %s, %llu bytes (%.2f:1 against 8-bit voxels)\n",
              a.output.c_str(), std::string(to_string(opt.format)).c_str(), source.extent.to_string().c_str(),
              source.steps, written.group_count(), std::string(to_string(stage1)).c_str(),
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
  app.add_option("-o,--output", a->output, "Output container (.pvtc), or with --part the part file")->required();
  app.add_option("--part", a->part,
                 "Encode part K of N of the groups (1 <= K <= N) into a part file; pvtc merge joins the N parts "
                 "into the container one encode would write (docs/importers.md, \"Encoding in parts\")");
  app.add_option("-f,--format", a->encode.format, "Payload format: " + names_of(kFormatFamilies))
      ->capture_default_str();
  auto* footprint =
      app.add_option("--footprint", a->encode.footprint,
                     "astc: block footprint WxH (4x4 to 12x12) or WxHxD (3x3x3 to 6x6x6): " + astc_footprint_names())
          ->capture_default_str();
  auto* group_steps =
      app.add_option("--group-steps", a->encode.group_steps, "astc: steps per group, 3 (in R, G, B) or 4 (R, G, B, A)")
          ->capture_default_str();
  app.add_option("--quality", a->encode.quality, "Encoder effort: " + names_of(kQualityNames))->capture_default_str();
  app.add_option("--profile", a->encode.profile, "Decode profile the encoder optimises for (see 'pvtc formats')")
      ->capture_default_str();
  app.add_option("--ccc", a->encode.ccc, "E-PVTC correction formula: " + names_of(kCccNames) + " (SPEC §4)")
      ->capture_default_str();
  app.add_flag("--even-precision", a->encode.even_precision, "Even out the 5/6/5-bit precision of the three steps");
  app.add_option("--lzo", a->encode.lzo, "Stage-1 compression of each group: none, fast (LZO1X-1) or best (LZO1X-999)")
      ->capture_default_str();
  add_import_options(app, a->import);
  auto* raw = app.add_option_group("raw input", "For headerless raw files");
  std::vector<CLI::Option*> raw_options;
  raw_options.push_back(raw->add_option("--raw-extent", a->raw.extent, "Volume size XxYxZ"));
  raw_options.push_back(raw->add_option("--raw-type", a->raw.type, "Voxel type: " + names_of(kVoxelTypeNames, ", "))
                            ->capture_default_str());
  raw_options.push_back(raw->add_option("--raw-steps", a->raw.steps, "Time steps in the file")->capture_default_str());
  raw_options.push_back(raw->add_option("--raw-spacing", a->raw.spacing, "Voxel spacing X,Y,Z")->capture_default_str());
  raw_options.push_back(
      raw->add_option("--raw-header-bytes", a->raw.header_bytes, "Bytes to skip at the start")->capture_default_str());
  raw_options.push_back(raw->add_flag("--raw-big-endian", a->raw.big_endian, "Multi-byte voxels are big-endian"));
  return [a, raw_options, footprint, group_steps] {
    bool raw_given = false;
    for (auto* o : raw_options) raw_given = raw_given || o->count() > 0;
    return run(*a, raw_given, footprint->count() > 0 || group_steps->count() > 0);
  };
}

PVTC_COMMAND(encode, "encode", "Encode an animation into a container (raw, PVTC, E-PVTC or ASTC, optional LZO)", setup);

}  // namespace
}  // namespace pvtc::cli
