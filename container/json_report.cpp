#include "container/json_report.h"

#include <nlohmann/json.hpp>

#include "codec/astc_footprints.h"

#include "codec/profile.h"

namespace pvtc {
namespace {
double ratio(double a, double b) { return b > 0 ? a / b : 0; }
}  // namespace

std::string info_json(const ContainerReader& r, const std::string& file) {
  const ContainerHeader& h = r.header();
  uint64_t stored = 0, decoded = 0;
  for (uint32_t g = 0; g < r.group_count(); ++g) stored += r.entry(g).stored_size, decoded += r.entry(g).decoded_size;
  // Against the animation as 8-bit voxels (SPEC §1), what a player would otherwise read.
  const double voxels = double(h.extent.voxels()) * h.steps;

  nlohmann::json j;
  j["file"] = file;
  j["file_bytes"] = r.file_size();
  j["format"] = to_string(h.format);
  j["layout"] = to_string(h.layout);
  j["stage1"] = to_string(h.stage1);
  j["extent"] = {h.extent.x, h.extent.y, h.extent.z};
  j["spacing"] = {h.spacing.x, h.spacing.y, h.spacing.z};
  j["steps"] = h.steps;
  j["range"] = {{"min", h.range.min}, {"max", h.range.max}, {"source_type", to_string(h.range.source_type)}};
  j["encoding"] = {{"quality", to_string(h.encoding.quality)},
                   {"profile", to_string(h.encoding.profile)},
                   {"ccc", to_string(h.encoding.ccc)},
                   {"even_precision", h.encoding.even_precision}};
  if (is_astc(h.format)) {  // only for ASTC: the other formats' reports keep their bytes
    const FormatInfo& info = format_info(h.format);
    j["astc"] = {{"footprint", footprint_name(info.block)}, {"steps_per_group", info.steps_per_group}};
  }
  nlohmann::json groups = nlohmann::json::array();
  for (uint32_t g = 0; g < r.group_count(); ++g) {
    const GroupEntry& e = r.entry(g);
    groups.push_back({{"group", g},
                      {"first_step", group_step(h.format, g, 0, h.steps)},
                      {"offset", e.offset},
                      {"stored_bytes", e.stored_size},
                      {"decoded_bytes", e.decoded_size},
                      {"stage1_ratio", ratio(double(e.decoded_size), double(e.stored_size))},
                      {"checksum", e.checksum}});
  }
  j["groups"] = groups;
  j["totals"] = {{"stored_bytes", stored},
                 {"decoded_bytes", decoded},
                 {"stage1_ratio", ratio(double(decoded), double(stored))},
                 {"voxel_bytes", uint64_t(voxels)},
                 {"overall_ratio", ratio(voxels, double(r.file_size()))}};
  return j.dump(2);
}

std::string_view verify_verdict(const VerifyReport& r) {
  switch (r.status) {
    case VerifyReport::Status::Ok:
      return "OK";
    case VerifyReport::Status::Damaged:
      return "DAMAGED";
    case VerifyReport::Status::NotContainer:
      break;
  }
  return "NOT A CONTAINER";
}

std::string verify_json(const VerifyReport& r, const std::string& file) {
  nlohmann::json j;
  j["file"] = file;
  j["result"] = verify_verdict(r);
  j["groups"] = r.groups;
  j["groups_good"] = r.groups_good;
  nlohmann::json problems = nlohmann::json::array();
  for (const auto& p : r.problems) {
    nlohmann::json q = {{"problem", p.problem}};
    q["group"] = p.group ? nlohmann::json(*p.group) : nlohmann::json(nullptr);
    problems.push_back(q);
  }
  j["problems"] = problems;
  return j.dump(2);
}

}  // namespace pvtc
