// read_result(): a result.json back as a SuiteResult, for `pvtc report` (several runs on one page).
#include <limits>

#include <nlohmann/json.hpp>

#include "compare/image_io.h"
#include "conform/report.h"
#include "util/error.h"
#include "util/text_file.h"

namespace pvtc::conform {
namespace {

using json = nlohmann::json;

double num(const json& j, const char* k, double fallback = 0) {
  return j.contains(k) && j[k].is_number() ? j[k].get<double>() : fallback;
}
std::string str(const json& j, const char* k) {
  return j.contains(k) && j[k].is_string() ? j[k].get<std::string>() : "";
}

BlockRef block_of(const json& j) {
  const auto v = j.get<std::array<uint32_t, 4>>();
  return {v[0], v[1], v[2], v[3]};
}

PixelDiagnosis diagnosis_of(const json& j, const std::filesystem::path& dir) {
  PixelDiagnosis d;
  const auto px = j.at("pixel").get<std::array<uint32_t, 2>>();
  d.pixel = {px[0], px[1], j.at("channel").get<int>(), j.at("difference").get<int>()};
  d.reference = j.at("reference").get<std::array<int, 4>>();
  d.driver = j.at("driver").get<std::array<int, 4>>();
  d.final_colour = j.at("final").get<std::array<uint8_t, 4>>();
  d.original_colour = j.at("original_final").get<std::array<uint8_t, 4>>();
  for (const json& s : j.at("samples")) {
    DiagnosisSample r;
    r.slice = s.at("slice").get<uint32_t>();
    r.v = s.at("v").get<std::array<float, 3>>();
    r.block = block_of(s.at("block"));
    r.value = s.at("value").get<float>();
    r.original_value = s.at("original_value").get<float>();
    r.tf = s.at("tf").get<std::array<uint8_t, 4>>();
    r.dst = s.at("dst").get<std::array<uint8_t, 4>>();
    r.contribution = s.at("contribution").get<std::array<int32_t, 4>>();
    d.samples.push_back(r);
  }
  for (const json& b : j.at("blocks"))
    d.blocks.push_back({block_of(b.at("block")), b.at("samples").get<uint32_t>(), b.at("weight").get<double>()});
  d.container = str(j, "container");
  d.block_command = str(j, "block_command");
  if (j.contains("block_map")) {
    d.block_map = compare::read_image(dir / j["block_map"].at("image").get<std::string>());
    d.block_map_slice = j["block_map"].at("slice").get<uint32_t>();
  }
  return d;
}

FrameCase frame_of(const json& j) {
  FrameCase c;
  c.dataset = j.at("dataset").get<std::string>();
  if (j.contains("data") && j["data"].is_string()) c.data = j["data"].get<std::string>();
  const auto size = j.at("size").get<std::array<uint32_t, 3>>();
  c.size = {size[0], size[1], size[2]};
  c.steps = j.at("steps").get<uint32_t>();
  c.seed = j.at("seed").get<uint64_t>();
  c.render_steps = j.at("render_steps").get<std::vector<uint32_t>>();
  const auto need = [](auto v, const std::string& what) {
    if (!v) throw std::invalid_argument("unknown " + what);
    return *v;
  };
  c.format = need(parse_format(j.at("format").get<std::string>()), "format");
  c.quality = need(parse_quality(j.at("quality").get<std::string>()), "quality");
  c.encode_profile = need(parse_profile(j.at("encode_profile").get<std::string>()), "encode_profile");
  if (j.at("reference_profile").is_string())
    c.reference_profile = need(parse_profile(j["reference_profile"].get<std::string>()), "reference_profile");
  c.ccc = need(parse_ccc(j.at("ccc").get<std::string>()), "ccc");
  c.rotate = j.at("rotate").get<std::array<double, 3>>();
  c.scale = j.at("scale").get<double>();
  c.slices = j.at("slices").get<uint32_t>();
  const auto image = j.at("image").get<std::array<uint32_t, 2>>();
  c.width = image[0];
  c.height = image[1];
  if (j.contains("region") && j["region"].is_array()) c.region = j["region"].get<std::array<uint32_t, 4>>();
  c.tf = j.at("tf").get<std::string>();
  if (j.contains("framebuffer"))
    c.framebuffer = need(reference::parse_framebuffer_format(j["framebuffer"].get<std::string>()), "framebuffer");
  if (j.contains("layers"))
    c.layers = need(reference::parse_layer_interpolation(j["layers"].get<std::string>()), "layers");
  c.expect = j.at("expect").get<std::string>() == "bounds" ? Expectation::Bounds : Expectation::Exact;
  c.tolerance_lsb = j.at("tolerance_lsb").get<double>();
  return c;
}

reference::Stage stage_of(const json& j) {
  if (!j.is_string()) return reference::Stage::None;
  return reference::parse_stage(j.get<std::string>()).value_or(reference::Stage::None);
}

}  // namespace

SuiteResult read_result(const std::filesystem::path& path) {
  const std::string text = read_text_file(path);
  const std::filesystem::path dir = path.parent_path();
  SuiteResult r;
  try {
    const json j = json::parse(text);
    r.suite = j.at("suite").get<std::string>();
    r.description = str(j, "description");
    r.driver = j.at("driver").get<std::string>();
    r.reference_model = str(j, "reference_model");
    r.identification = str(j, "identification");
    r.reference_profile = str(j, "reference_profile");
    r.suite_option = str(j, "suite_option");
    r.driver_option = str(j, "driver_option");
    r.fails_list = str(j, "fails_list");
    r.seconds = num(j, "seconds");
    for (const json& jc : j.at("cases")) {
      CaseResult c;
      c.name = jc.at("name").get<std::string>();
      c.description = str(jc, "description");
      c.kind = str(jc, "kind") == "probe" ? Case::Kind::Probe : Case::Kind::Frame;
      c.verdict = parse_verdict(jc.at("verdict").get<std::string>()).value_or(CaseVerdict::Failed);
      if (jc.contains("defects"))
        for (const json& d : jc["defects"])
          if (const reference::DriverDefect* x = reference::find_defect(d.get<std::string>())) c.defects.add(x->id);
      c.outcome = plain_outcome(c.verdict);  // results before fails lists carry no "outcome"
      for (Outcome o :
           {Outcome::Pass, Outcome::Failure, Outcome::Expected, Outcome::UnexpectedPass, Outcome::NewFailure})
        if (str(jc, "outcome") == to_string(o)) c.outcome = o;
      c.expected = str(jc, "expected");
      c.first_stage = stage_of(jc.at("first_stage"));
      c.message = str(jc, "message");
      c.seconds = num(jc, "seconds");
      if (jc.contains("frame")) c.frame = frame_of(jc["frame"]);
      if (jc.contains("steps"))
        for (const json& js : jc["steps"]) {
          StepResult s;
          s.step = js.at("step").get<uint32_t>();
          compare::Metrics& m = s.metrics;
          m.max.error = num(js, "max_error");
          const auto at = js.at("max_at").get<std::array<int, 3>>();
          m.max.x = at[0], m.max.y = at[1], m.max.channel = at[2];
          m.mean_error = num(js, "mean_error");
          m.rmse = num(js, "rmse");
          m.psnr = num(js, "psnr", std::numeric_limits<double>::infinity());
          m.ssim = num(js, "ssim", 1);
          m.fail.pixels = js.at("differing_pixels").get<uint64_t>();
          m.fail.percent = num(js, "differing_percent");
          s.differing_pixels = m.fail.pixels;
          if (js.contains("images")) {
            s.reference = compare::read_image(dir / js["images"].at("reference").get<std::string>());
            s.driver = compare::read_image(dir / js["images"].at("driver").get<std::string>());
            s.difference = compare::read_image(dir / js["images"].at("difference").get<std::string>());
          }
          if (js.contains("diagnosis")) s.diagnosis = diagnosis_of(js["diagnosis"], dir);
          c.steps.push_back(std::move(s));
        }
      if (jc.contains("stages"))
        for (const json& st : jc["stages"]) {
          StageCheck k;
          k.stage = stage_of(st.at("stage"));
          k.probe = str(st, "probe");
          k.exact = st.at("exact").get<bool>();
          k.within_bounds = st.at("within_bounds").get<bool>();
          k.detail = str(st, "detail");
          if (st.contains("block")) k.block = block_of(st["block"]);
          c.stages.push_back(std::move(k));
        }
      if (jc.contains("probe")) {
        gpu::ProbeResult p;
        const json& jp = jc["probe"];
        p.name = str(jp, "name");
        p.passed = jp.at("passed").get<bool>();
        p.notes = jp.at("notes").get<std::vector<std::string>>();
        for (const json& pc : jp.at("cases")) {
          gpu::ProbeCase q;
          q.name = str(pc, "name");
          q.model = str(pc, "model");
          q.worst = str(pc, "worst");
          // "role" (model, bound, info) since probe cases carry one; older files: must_match only.
          const std::string role = str(pc, "role");
          q.role = role == "bound"                                                        ? gpu::CaseRole::Bound
                   : role == "info" || (role.empty() && !pc.at("must_match").get<bool>()) ? gpu::CaseRole::Info
                                                                                          : gpu::CaseRole::Model;
          q.samples = pc.at("samples").get<uint64_t>();
          q.mismatches = pc.at("mismatches").get<uint64_t>();
          q.max_abs_diff = pc.at("max_abs_diff").get<int>();
          p.cases.push_back(q);
        }
        c.probe = std::move(p);
      }
      r.cases.push_back(std::move(c));
    }
  } catch (const json::exception& e) {
    throw FileError(path, std::string("not a conformance result: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw FileError(path, std::string("not a conformance result: ") + e.what());
  }
  return r;
}

}  // namespace pvtc::conform
