// result.json (docs/conformance.md, "Reports"), written and read in one place: one to_json/from_json pair
// beside each struct (nlohmann's ADL pair, which `ojson(x)` and `j.get<T>()` find), so that each key is
// named once per direction, next to its reading. Writing keeps the keys in the order written (ordered_json:
// the files stay byte for byte what they were); reading keeps what older results may lack optional (the
// opt_* helpers and the contains() checks), and every other key required, as they always were.
// The pairs are static rather than in an unnamed namespace: argument-dependent lookup finds them only in
// their struct's own namespace. The structs whose JSON names image files beside result.json (a step's
// images, a diagnosis's block map) take that context as a third argument, which an ADL pair cannot.
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "compare/image_io.h"
#include "conform/report.h"
#include "util/error.h"
#include "util/text_file.h"

namespace pvtc {
namespace {

using ojson = nlohmann::ordered_json;  // written: keys in insertion order
using json = nlohmann::json;           // read

// JSON has no infinity: an identical frame's PSNR is written as null (as nlohmann-json writes non-finite).
ojson number(double v) { return std::isfinite(v) ? ojson(v) : ojson(nullptr); }
ojson text_or_null(const std::string& s) { return s.empty() ? ojson(nullptr) : ojson(s); }

// Keys older results may lack, or hold null for: a fallback instead of an error.
double opt_number(const json& j, const char* k, double fallback = 0) {
  return j.contains(k) && j[k].is_number() ? j[k].get<double>() : fallback;
}
std::string opt_text(const json& j, const char* k) {
  return j.contains(k) && j[k].is_string() ? j[k].get<std::string>() : "";
}

// The elements of a list read one by one (iterating a null reads none, as results have always been read).
template <class T>
std::vector<T> list_of(const json& j) {
  std::vector<T> out;
  for (const json& e : j) out.push_back(e.get<T>());
  return out;
}

// A name read back through its parser: an unknown one is an error naming the key.
template <class Parse>
auto parsed(const json& j, const char* k, Parse parse) {
  const auto v = parse(j.at(k).template get<std::string>());
  if (!v) throw std::invalid_argument(std::string("unknown ") + k);
  return *v;
}

reference::Stage stage_of(const json& j) {
  if (!j.is_string()) return reference::Stage::None;
  return reference::parse_stage(j.get<std::string>()).value_or(reference::Stage::None);
}
ojson stage_or_null(reference::Stage s) {
  return s == reference::Stage::None ? ojson(nullptr) : ojson(std::string(reference::to_string(s)));
}

}  // namespace

namespace compare {

static void to_json(ojson& j, const Metrics& m) {
  j = {{"max_error", m.max.error},
       {"max_at", {m.max.x, m.max.y, m.max.channel}},
       {"mean_error", m.mean_error},
       {"rmse", m.rmse},
       {"psnr", number(m.psnr)},
       {"ssim", number(m.ssim)},
       {"differing_pixels", m.fail.pixels},
       {"differing_percent", m.fail.percent}};
}
static void from_json(const json& j, Metrics& m) {
  m.max.error = opt_number(j, "max_error");
  const auto at = j.at("max_at").get<std::array<int, 3>>();
  m.max.x = at[0], m.max.y = at[1], m.max.channel = at[2];
  m.mean_error = opt_number(j, "mean_error");
  m.rmse = opt_number(j, "rmse");
  m.psnr = opt_number(j, "psnr", std::numeric_limits<double>::infinity());
  m.ssim = opt_number(j, "ssim", 1);
  m.fail.pixels = j.at("differing_pixels").get<uint64_t>();
  m.fail.percent = opt_number(j, "differing_percent");
}

}  // namespace compare

namespace gpu {

static void to_json(ojson& j, const ProbeCase& p) {
  j = {{"name", p.name},
       {"model", p.model},
       {"defects", p.defects.names()},
       {"must_match", p.must_match()},
       {"role", std::string(to_string(p.role))},
       {"samples", p.samples},
       {"mismatches", p.mismatches},
       {"max_abs_diff", p.max_abs_diff},
       {"worst", p.worst}};
}
static void from_json(const json& j, ProbeCase& p) {
  p.name = opt_text(j, "name");
  p.model = opt_text(j, "model");
  p.worst = opt_text(j, "worst");
  // "role" (model, bound, info) since probe cases carry one; older files: must_match only.
  const std::string role = opt_text(j, "role");
  p.role = role == "bound"                                                       ? CaseRole::Bound
           : role == "info" || (role.empty() && !j.at("must_match").get<bool>()) ? CaseRole::Info
                                                                                 : CaseRole::Model;
  p.samples = j.at("samples").get<uint64_t>();
  p.mismatches = j.at("mismatches").get<uint64_t>();
  p.max_abs_diff = j.at("max_abs_diff").get<int>();
}

// What the JSON does not carry (the stage, the matched models) stays empty.
static void to_json(ojson& j, const ProbeResult& r) {
  j = {{"name", r.name}, {"passed", r.passed}, {"cases", r.cases}, {"notes", r.notes}};
}
static void from_json(const json& j, ProbeResult& r) {
  r.name = opt_text(j, "name");
  r.passed = j.at("passed").get<bool>();
  r.notes = j.at("notes").get<std::vector<std::string>>();
  r.cases = list_of<ProbeCase>(j.at("cases"));
}

}  // namespace gpu

namespace conform {

static void to_json(ojson& j, const BlockRef& b) { j = ojson::array({b.group, b.bx, b.by, b.z}); }
static void from_json(const json& j, BlockRef& b) {
  const auto v = j.get<std::array<uint32_t, 4>>();
  b = {v[0], v[1], v[2], v[3]};
}

static void to_json(ojson& j, const DiagnosisSample& s) {
  j = {{"slice", s.slice},
       {"v", s.v},
       {"block", s.block},
       {"value", s.value},
       {"original_value", s.original_value},
       {"tf", s.tf},
       {"dst", s.dst},
       {"contribution", s.contribution}};
}
static void from_json(const json& j, DiagnosisSample& s) {
  s.slice = j.at("slice").get<uint32_t>();
  s.v = j.at("v").get<std::array<float, 3>>();
  s.block = j.at("block").get<BlockRef>();
  s.value = j.at("value").get<float>();
  s.original_value = j.at("original_value").get<float>();
  s.tf = j.at("tf").get<std::array<uint8_t, 4>>();
  s.dst = j.at("dst").get<std::array<uint8_t, 4>>();
  s.contribution = j.at("contribution").get<std::array<int32_t, 4>>();
}

static void to_json(ojson& j, const DiagnosisBlock& b) {
  j = {{"block", b.block}, {"samples", b.samples}, {"weight", b.weight}};
}
static void from_json(const json& j, DiagnosisBlock& b) {
  b = {j.at("block").get<BlockRef>(), j.at("samples").get<uint32_t>(), j.at("weight").get<double>()};
}

// `block_map_file`: the name of the block map's image beside result.json; empty: none written.
static void to_json(ojson& j, const PixelDiagnosis& d, const std::string& block_map_file) {
  j = {{"pixel", {d.pixel.x, d.pixel.y}},    {"channel", d.pixel.channel}, {"difference", d.pixel.difference},
       {"reference", d.reference},           {"driver", d.driver},         {"final", d.final_colour},
       {"original_final", d.original_colour}};
  j["samples"] = d.samples;
  j["blocks"] = d.blocks;
  if (!block_map_file.empty()) j["block_map"] = {{"image", block_map_file}, {"slice", d.block_map_slice}};
  j["container"] = text_or_null(d.container);
  j["block_command"] = text_or_null(d.block_command);
}
// `dir`: where the block map's image lies.
static void from_json(const json& j, PixelDiagnosis& d, const std::filesystem::path& dir) {
  const auto px = j.at("pixel").get<std::array<uint32_t, 2>>();
  d.pixel = {px[0], px[1], j.at("channel").get<int>(), j.at("difference").get<int>()};
  d.reference = j.at("reference").get<std::array<int, 4>>();
  d.driver = j.at("driver").get<std::array<int, 4>>();
  d.final_colour = j.at("final").get<std::array<uint8_t, 4>>();
  d.original_colour = j.at("original_final").get<std::array<uint8_t, 4>>();
  d.samples = list_of<DiagnosisSample>(j.at("samples"));
  d.blocks = list_of<DiagnosisBlock>(j.at("blocks"));
  d.container = opt_text(j, "container");
  d.block_command = opt_text(j, "block_command");
  if (j.contains("block_map")) {
    d.block_map = compare::read_image(dir / j["block_map"].at("image").get<std::string>());
    d.block_map_slice = j["block_map"].at("slice").get<uint32_t>();
  }
}

// `case_name` non-empty: the step names its images (image_file) where it has them.
static void to_json(ojson& j, const StepResult& s, const std::string& case_name) {
  j = s.metrics;
  j["step"] = s.step;
  const bool images = !case_name.empty();
  if (images && s.differing_pixels && !s.reference.empty())
    j["images"] = {{"reference", image_file(case_name, s.step, "reference")},
                   {"driver", image_file(case_name, s.step, "driver")},
                   {"difference", image_file(case_name, s.step, "difference")}};
  if (s.diagnosis)
    to_json(j["diagnosis"], *s.diagnosis,
            images && !s.diagnosis->block_map.empty() ? image_file(case_name, s.step, "blockmap") : std::string());
}
static void from_json(const json& j, StepResult& s, const std::filesystem::path& dir) {
  s.step = j.at("step").get<uint32_t>();
  s.metrics = j.get<compare::Metrics>();
  s.differing_pixels = s.metrics.fail.pixels;
  if (j.contains("images")) {
    s.reference = compare::read_image(dir / j["images"].at("reference").get<std::string>());
    s.driver = compare::read_image(dir / j["images"].at("driver").get<std::string>());
    s.difference = compare::read_image(dir / j["images"].at("difference").get<std::string>());
  }
  if (j.contains("diagnosis")) from_json(j["diagnosis"], s.diagnosis.emplace(), dir);
}

static void to_json(ojson& j, const StageCheck& s) {
  j = {{"stage", std::string(reference::to_string(s.stage))},
       {"probe", s.probe},
       {"exact", s.exact},
       {"within_bounds", s.within_bounds},
       {"detail", s.detail}};
  if (s.block) j["block"] = *s.block;
}
static void from_json(const json& j, StageCheck& s) {
  s.stage = stage_of(j.at("stage"));
  s.probe = opt_text(j, "probe");
  s.exact = j.at("exact").get<bool>();
  s.within_bounds = j.at("within_bounds").get<bool>();
  s.detail = opt_text(j, "detail");
  if (j.contains("block")) s.block = j["block"].get<BlockRef>();
}

static void to_json(ojson& j, const FrameCase& c) {
  j = {
      {"dataset", c.dataset},
      {"data", text_or_null(c.data)},
      {"size", {c.size.x, c.size.y, c.size.z}},
      {"steps", c.steps},
      {"seed", c.seed},
      {"render_steps", c.render_steps},
      {"format", std::string(to_string(c.format))},
      {"quality", std::string(to_string(c.quality))},
      {"encode_profile", std::string(to_string(c.encode_profile))},
      {"reference_profile", c.reference_profile ? ojson(std::string(to_string(*c.reference_profile))) : ojson(nullptr)},
      {"ccc", std::string(to_string(c.ccc))},
      {"rotate", c.rotate},
      {"scale", c.scale},
      {"slices", c.slices},
      {"image", {c.width, c.height}},
      {"region", c.region[2] ? ojson(c.region) : ojson(nullptr)},
      {"tf", c.tf},
      {"framebuffer", std::string(reference::to_string(c.framebuffer))},
      {"layers", std::string(reference::to_string(c.layers))},
      {"expect", std::string(to_string(c.expect))},
      {"tolerance_lsb", c.tolerance_lsb}};
}
static void from_json(const json& j, FrameCase& c) {
  c.dataset = j.at("dataset").get<std::string>();
  if (j.contains("data") && j["data"].is_string()) c.data = j["data"].get<std::string>();
  const auto size = j.at("size").get<std::array<uint32_t, 3>>();
  c.size = {size[0], size[1], size[2]};
  c.steps = j.at("steps").get<uint32_t>();
  c.seed = j.at("seed").get<uint64_t>();
  c.render_steps = j.at("render_steps").get<std::vector<uint32_t>>();
  c.format = parsed(j, "format", parse_format);
  c.quality = parsed(j, "quality", parse_quality);
  c.encode_profile = parsed(j, "encode_profile", parse_profile);
  if (j.at("reference_profile").is_string()) c.reference_profile = parsed(j, "reference_profile", parse_profile);
  c.ccc = parsed(j, "ccc", parse_ccc);
  c.rotate = j.at("rotate").get<std::array<double, 3>>();
  c.scale = j.at("scale").get<double>();
  c.slices = j.at("slices").get<uint32_t>();
  const auto image = j.at("image").get<std::array<uint32_t, 2>>();
  c.width = image[0];
  c.height = image[1];
  if (j.contains("region") && j["region"].is_array()) c.region = j["region"].get<std::array<uint32_t, 4>>();
  c.tf = j.at("tf").get<std::string>();
  if (j.contains("framebuffer")) c.framebuffer = parsed(j, "framebuffer", reference::parse_framebuffer_format);
  if (j.contains("layers")) c.layers = parsed(j, "layers", reference::parse_layer_interpolation);
  c.expect = j.at("expect").get<std::string>() == "bounds" ? Expectation::Bounds : Expectation::Exact;
  c.tolerance_lsb = j.at("tolerance_lsb").get<double>();
}

// `run`: the result the case belongs to (its reduce command); `with_images`: the steps name their images.
static void to_json(ojson& j, const CaseResult& c, const SuiteResult& run, bool with_images) {
  j = {{"name", c.name},
       {"kind", std::string(kind_name(c.kind))},
       {"verdict", std::string(to_string(c.verdict))},
       {"first_stage", stage_or_null(c.first_stage)},
       {"message", c.message},
       {"seconds", c.seconds},
       {"description", c.description},
       {"outcome", std::string(to_string(c.outcome))},
       {"expected", text_or_null(c.expected)}};
  if (c.verdict == CaseVerdict::KnownDefect) {
    ojson d = ojson::array();
    c.defects.for_each([&](const reference::DriverDefect& x) { d.push_back(std::string(x.name)); });
    j["defects"] = d;
  }
  if (c.kind == Case::Kind::Frame && (c.verdict == CaseVerdict::KnownDefect || c.verdict == CaseVerdict::Failed))
    j["reduce_command"] = reduce_command(run, c);
  if (c.frame) j["frame"] = *c.frame;
  if (!c.steps.empty()) {
    ojson& steps = j["steps"] = ojson::array();
    for (const StepResult& s : c.steps) to_json(steps.emplace_back(), s, with_images ? c.name : std::string());
  }
  if (!c.stages.empty()) j["stages"] = c.stages;
  if (c.probe) j["probe"] = *c.probe;
}
// `dir`: where the steps' images lie.
static void from_json(const json& j, CaseResult& c, const std::filesystem::path& dir) {
  c.name = j.at("name").get<std::string>();
  c.description = opt_text(j, "description");
  c.kind = opt_text(j, "kind") == kind_name(Case::Kind::Probe) ? Case::Kind::Probe : Case::Kind::Frame;
  c.verdict = parse_verdict(j.at("verdict").get<std::string>()).value_or(CaseVerdict::Failed);
  if (j.contains("defects"))
    for (const json& d : j["defects"])
      if (const reference::DriverDefect* x = reference::find_defect(d.get<std::string>())) c.defects.add(x->id);
  c.outcome = plain_outcome(c.verdict);  // results before fails lists carry no "outcome"
  for (Outcome o : {Outcome::Pass, Outcome::Failure, Outcome::Expected, Outcome::UnexpectedPass, Outcome::NewFailure})
    if (opt_text(j, "outcome") == to_string(o)) c.outcome = o;
  c.expected = opt_text(j, "expected");
  c.first_stage = stage_of(j.at("first_stage"));
  c.message = opt_text(j, "message");
  c.seconds = opt_number(j, "seconds");
  if (j.contains("frame")) c.frame = j["frame"].get<FrameCase>();
  if (j.contains("steps"))
    for (const json& s : j["steps"]) from_json(s, c.steps.emplace_back(), dir);
  if (j.contains("stages")) c.stages = list_of<StageCheck>(j["stages"]);
  if (j.contains("probe")) c.probe = j["probe"].get<gpu::ProbeResult>();
}

static void to_json(ojson& j, const SuiteResult& r, bool with_images) {
  j = {{"suite", r.suite},
       {"description", r.description},
       {"driver", r.driver},
       {"reference_model", r.reference_model},
       {"identification", r.identification},
       {"reference_profile", text_or_null(r.reference_profile)},
       {"suite_option", r.suite_option},
       {"driver_option", r.driver_option},
       {"seconds", r.seconds},
       {"passed", r.passed()}};
  j["counts"] = {{"bit-exact", r.count(CaseVerdict::BitExact)},
                 {"within-bounds", r.count(CaseVerdict::WithinBounds)},
                 {"known-defect", r.count(CaseVerdict::KnownDefect)},
                 {"failed", r.count(CaseVerdict::Failed)},
                 {"skipped", r.skipped.size()}};
  // With a fails list (--expect): what it expected and what came of it.
  j["fails_list"] = text_or_null(r.fails_list);
  j["outcomes"] = {{"pass", r.count(Outcome::Pass)},
                   {"failure", r.count(Outcome::Failure)},
                   {"expected", r.count(Outcome::Expected)},
                   {"unexpected-pass", r.count(Outcome::UnexpectedPass)},
                   {"new-failure", r.count(Outcome::NewFailure)}};
  j["skipped"] = r.skipped;  // not run: not for the reference's driver model (the cases' "models")
  ojson& cases = j["cases"] = ojson::array();
  for (const CaseResult& c : r.cases) to_json(cases.emplace_back(), c, r, with_images);
}
// `dir`: the directory of result.json, where its images lie. The counts and outcomes are not read: they
// follow from the cases.
static void from_json(const json& j, SuiteResult& r, const std::filesystem::path& dir) {
  r.suite = j.at("suite").get<std::string>();
  r.description = opt_text(j, "description");
  r.driver = j.at("driver").get<std::string>();
  r.reference_model = opt_text(j, "reference_model");
  r.identification = opt_text(j, "identification");
  r.reference_profile = opt_text(j, "reference_profile");
  r.suite_option = opt_text(j, "suite_option");
  r.driver_option = opt_text(j, "driver_option");
  r.fails_list = opt_text(j, "fails_list");
  r.seconds = opt_number(j, "seconds");
  for (const json& c : j.at("cases")) from_json(c, r.cases.emplace_back(), dir);
}

std::string to_json(const SuiteResult& r, bool with_images) {
  ojson j;
  to_json(j, r, with_images);
  return j.dump(2) + "\n";
}

SuiteResult read_result(const std::filesystem::path& path) {
  const std::string text = read_text_file(path);
  SuiteResult r;
  try {
    from_json(json::parse(text), r, path.parent_path());
  } catch (const json::exception& e) {
    throw FileError(path, std::string("not a conformance result: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw FileError(path, std::string("not a conformance result: ") + e.what());
  }
  return r;
}

}  // namespace conform
}  // namespace pvtc
