#include "conform/suite.h"

#include <cstdlib>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "util/error.h"

namespace pvtc::conform {
namespace {

using json = nlohmann::json;

// Reads the fields of one case (the suite's defaults merged under it), naming case and field in errors.
class Fields {
public:
  Fields(const json& j, std::filesystem::path source, std::string where)
      : j_(j), source_(std::move(source)), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw FileError(source_, where_ + ": \"" + field + "\": " + problem);
  }
  bool has(const char* k) const { return j_.contains(k); }
  template <class T>
  void get(const char* k, T& out) const {
    if (!has(k)) return;
    check_integers<T>(k, j_.at(k));
    try {
      out = j_.at(k).get<T>();
    } catch (const json::exception& e) {
      fail(k, std::string("wrong type (") + e.what() + ")");
    }
  }
  template <class T, class Parse>
  void parse(const char* k, T& out, Parse p, const char* choices) const {
    if (!has(k)) return;
    std::string s;
    get(k, s);
    const auto v = p(s);
    if (!v) fail(k, "'" + s + "' is not one of " + choices);
    out = *v;
  }

private:
  // nlohmann converts any number to an integer field with a plain cast: 1e76 into a uint32_t is undefined
  // behaviour, and -1 or 2^32 + 1 silently wrap (found by fuzz/suite_fuzz). Integer fields (and lists of
  // them) take integers in range only.
  template <class T>
  void check_integers(const char* k, const json& v) const {
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      using limits = std::numeric_limits<T>;
      const bool ok = v.is_number_integer() &&
                      (v.is_number_unsigned() ? v.get<uint64_t>() <= uint64_t(limits::max())
                                              : std::is_signed_v<T> && v.get<int64_t>() >= int64_t(limits::min()));
      if (!ok) fail(k, "must be an integer in " + std::to_string(limits::min()) + ".." + std::to_string(limits::max()));
    } else if constexpr (requires { typename T::value_type; } && !std::is_same_v<T, std::string>) {
      if (v.is_array())
        for (const json& e : v) check_integers<typename T::value_type>(k, e);
    }
  }

  const json& j_;
  std::filesystem::path source_;
  std::string where_;
};

std::optional<Expectation> parse_expectation(std::string_view s) {
  if (s == "exact") return Expectation::Exact;
  if (s == "bounds") return Expectation::Bounds;
  return std::nullopt;
}

FrameCase parse_frame(const Fields& f) {
  FrameCase c;
  f.get("dataset", c.dataset);
  if (f.has("size")) {
    std::vector<uint32_t> s;
    f.get("size", s);
    if (s.size() != 3 || !s[0] || !s[1] || !s[2]) f.fail("size", "must be [X, Y, Z], each at least 1");
    c.size = {s[0], s[1], s[2]};
  }
  f.get("steps", c.steps);
  f.get("seed", c.seed);
  if (c.steps == 0) f.fail("steps", "must be at least 1");
  f.get("render_steps", c.render_steps);
  if (c.render_steps.empty()) f.fail("render_steps", "must list at least one step");
  for (uint32_t t : c.render_steps)
    if (t >= c.steps) f.fail("render_steps", "step " + std::to_string(t) + " >= steps " + std::to_string(c.steps));
  f.parse("format", c.format, parse_format, "raw, pvtc, epvtc");
  f.parse("quality", c.quality, parse_quality, "fast, high, max");
  f.parse("encode_profile", c.encode_profile, parse_profile, profile_names().c_str());
  f.parse("reference_profile", c.reference_profile, parse_profile, profile_names().c_str());
  f.parse("ccc", c.ccc, parse_ccc, "exact, thesis");
  if (f.has("rotate")) {
    std::vector<double> r;
    f.get("rotate", r);
    if (r.size() != 3) f.fail("rotate", "must be [X, Y, Z] degrees");
    c.rotate = {r[0], r[1], r[2]};
  }
  f.get("scale", c.scale);
  f.get("slices", c.slices);
  if (f.has("image")) {
    std::vector<uint32_t> s;
    f.get("image", s);
    if (s.size() != 2 || !s[0] || !s[1]) f.fail("image", "must be [WIDTH, HEIGHT], each at least 1");
    c.width = s[0], c.height = s[1];
  }
  f.get("tf", c.tf);
  f.parse("framebuffer", c.framebuffer, reference::parse_framebuffer_format, "rgba8, rgba16f, rgba32f");
  f.parse("layers", c.layers, reference::parse_layer_interpolation, "fixed8, float");
  f.parse("expect", c.expect, parse_expectation, "exact, bounds");
  f.get("tolerance_lsb", c.tolerance_lsb);
  if (!(c.tolerance_lsb >= 0)) f.fail("tolerance_lsb", "must be >= 0");
  return c;
}

}  // namespace

std::string_view to_string(Expectation e) { return e == Expectation::Exact ? "exact" : "bounds"; }

Suite parse_suite(std::string_view text, const std::filesystem::path& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw FileError(source, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("cases") || !j["cases"].is_array())
    throw FileError(source, "a suite is an object with a \"cases\" array");
  Suite s;
  s.source = source;
  // json::value() throws type_error for a field of another type (found by fuzz/suite_fuzz).
  for (const char* k : {"name", "description"})
    if (j.contains(k) && !j[k].is_string()) throw FileError(source, "\"" + std::string(k) + "\" must be a string");
  s.name = j.value("name", source.stem().string());
  s.description = j.value("description", "");
  const json defaults = j.value("defaults", json::object());
  if (!defaults.is_object()) throw FileError(source, "\"defaults\" must be an object");
  std::set<std::string> names;
  for (size_t i = 0; i < j["cases"].size(); ++i) {
    const json& cj = j["cases"][i];
    if (!cj.is_object() || !cj.contains("name") || !cj["name"].is_string())
      throw FileError(source, "case " + std::to_string(i) + " needs a \"name\" string");
    Case c;
    c.name = cj["name"].get<std::string>();
    if (!names.insert(c.name).second) throw FileError(source, "case name '" + c.name + "' appears twice");
    json merged = defaults;
    merged.update(cj);
    const Fields f(merged, source, "case '" + c.name + "'");
    f.get("description", c.description);
    std::string type = "frame";
    f.get("type", type);
    if (type == "probe") {
      c.kind = Case::Kind::Probe;
      f.get("probe", c.probe.probe);
      if (c.probe.probe.empty()) f.fail("probe", "a probe case names its probe (pvtc probe --help)");
      f.get("samples", c.probe.samples);
      f.get("seed", c.probe.seed);
    } else if (type == "frame") {
      c.kind = Case::Kind::Frame;
      c.frame = parse_frame(f);
    } else {
      f.fail("type", "'" + type + "' is not one of probe, frame");
    }
    s.cases.push_back(std::move(c));
  }
  return s;
}

Suite load_suite(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open the suite file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_suite(ss.str(), path);
}

std::filesystem::path default_suite_dir() {
  if (const char* d = std::getenv("PVTC_SUITE_DIR"); d && *d) return d;
  // A build tree finds the source tree's suites; an installed tool, the copy installed beside it
  // (PREFIX/bin/pvtc -> PREFIX/share/pvtc/suites).
  if (std::filesystem::is_directory(PVTC_SUITE_DIR)) return PVTC_SUITE_DIR;
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = exe.parent_path().parent_path() / "share" / "pvtc" / "suites";
    if (std::filesystem::is_directory(installed)) return installed;
  }
  return PVTC_SUITE_DIR;
}

Suite resolve_suite(const std::string& name_or_path, const std::filesystem::path& suite_dir) {
  const std::filesystem::path named = suite_dir / (name_or_path + ".json");
  if (name_or_path.find('/') == std::string::npos && name_or_path.find('.') == std::string::npos) {
    if (!std::filesystem::exists(named))
      throw UsageError("no suite named '" + name_or_path + "' in " + suite_dir.string());
    return load_suite(named);
  }
  return load_suite(name_or_path);
}

bool matches(std::string_view pattern, std::string_view name) {
  if (pattern.empty()) return true;
  // Iterative glob match with backtracking to the last '*'.
  size_t p = 0, n = 0, star = std::string_view::npos, mark = 0;
  while (n < name.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n])) {
      ++p, ++n;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++, mark = n;
    } else if (star != std::string_view::npos) {
      p = star + 1, n = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

}  // namespace pvtc::conform
