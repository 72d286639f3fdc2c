// report.html (docs/conformance.md, "Reports"): the summary matrix, the failing cases with their diagnoses,
// then every case. Plain HTML with inline CSS; images as data: URIs.
#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "compare/report.h"
#include "conform/report.h"

namespace pvtc::conform {
namespace {

std::string esc(std::string_view s) { return xml_escape(s); }

std::string stage_name(reference::Stage s) {
  return s == reference::Stage::None ? "-" : std::string(reference::to_string(s));
}

int severity(CaseVerdict v) {
  switch (v) {
    case CaseVerdict::Failed:
      return 3;
    case CaseVerdict::KnownDefect:
      return 2;
    case CaseVerdict::WithinBounds:
      return 1;
    case CaseVerdict::BitExact:
      break;
  }
  return 0;
}

// A case the page shows in full: failed, a known defect, or a pass the fails list did not expect.
bool shown_in_full(const CaseResult& c) {
  return c.verdict == CaseVerdict::Failed || c.verdict == CaseVerdict::KnownDefect ||
         c.outcome == Outcome::UnexpectedPass;
}

// The verdict in words, with the defect for a known one.
std::string verdict_text(const CaseResult& c) {
  std::string v(to_string(c.verdict));
  if (c.verdict == CaseVerdict::KnownDefect) v += " " + c.defects.names();
  return v;
}

// What the fails list made of the case, in words ("" without a list or for a plain pass).
std::string outcome_text(const CaseResult& c) {
  switch (c.outcome) {
    case Outcome::Expected:
      return "expected (fails list: " + c.expected + ")";
    case Outcome::UnexpectedPass:
      return "unexpected pass (fails list: " + c.expected + "; fixed? update the list)";
    case Outcome::NewFailure:
      return "new failure (fails list: " + (c.expected.empty() ? std::string("pass") : c.expected) + ")";
    default:
      return "";
  }
}

std::string anchor(size_t run, const std::string& name) {
  std::string a = "r" + std::to_string(run) + "-";
  for (char c : name) a += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
  return a;
}

std::string rgba(const auto& t) {
  char b[48];
  std::snprintf(b, sizeof b, "%d %d %d %d", int(t[0]), int(t[1]), int(t[2]), int(t[3]));
  return b;
}

std::string signed_rgba(const std::array<int32_t, 4>& t) {
  char b[48];
  std::snprintf(b, sizeof b, "%+d %+d %+d %+d", t[0], t[1], t[2], t[3]);
  return b;
}

std::string block_text(const BlockRef& b) {
  return std::to_string(b.bx) + "," + std::to_string(b.by) + "," + std::to_string(b.z);
}

const char* kStyle =
    "body{font-family:sans-serif;margin:1.5em;color:#222;overflow-wrap:break-word}table{border-collapse:collapse;"
    "margin:0.5em 0}"
    "td,th{border:1px solid #ccc;padding:3px 7px;vertical-align:top;text-align:left}th{background:#eee}"
    ".bit-exact{background:#cfc}.within-bounds{background:#ffc}.known-defect{background:#fbd5a5}.failed{background:#"
    "f9b4b4}.none{background:#f4f4f4;"
    "color:#999}"
    "table.matrix td.cell{text-align:center;min-width:9em}table.matrix a{color:inherit}"
    "img{image-rendering:pixelated;width:144px;border:1px solid #888;background:#fff}"
    ".diag{display:flex;gap:1em;align-items:flex-start}.diag>div:first-child{flex:0 1 auto}.side{flex:1 1 20em}"
    ".side p{margin:0 0 0.5em}"
    ".shot{position:relative;display:inline-block;margin-right:6px}.shot img{display:block;width:200px}"
    ".mark{position:absolute;outline:2px solid #f0f;box-sizing:border-box}"
    ".case{border:2px solid #d66;border-radius:4px;padding:0 1em 0.5em;margin:0.8em 0}.case h3{margin:0.5em 0 0}"
    ".case p{margin:0.3em 0}.chip{font-size:80%;padding:1px 6px;border-radius:3px;font-weight:normal}h4{margin:0.6em 0 "
    "0.2em}"
    "ul.stages{columns:2;margin:0.2em 0;font-size:90%}h1{margin:0.2em 0}"
    "table.trace td{font-family:monospace;font-size:12px;padding:1px 6px}table.trace tr.hit td{background:#fde2e2}"
    "code{background:#f2f2f2;padding:2px 5px;border-radius:3px;font-size:90%;overflow-wrap:anywhere}"
    ".scroll{overflow-x:auto;max-width:100%}.diag{flex-wrap:wrap}.diag>div{max-width:100%}.shot img{max-width:100%}"
    "ul.stages{overflow-wrap:anywhere}.case{overflow-wrap:anywhere}small{color:#555}h2{margin:0.8em 0 "
    "0.3em}ul{margin:0.3em "
    "0}";

// One image with the worst pixel outlined.
void marked_image(std::ostringstream& o, const compare::Image& img, const WorstPixel& p, const char* caption) {
  const double w = 100.0 / img.width(), h = 100.0 / img.height();
  char style[160];
  std::snprintf(style, sizeof style, "left:%.3f%%;top:%.3f%%;width:%.3f%%;height:%.3f%%", p.x * w, p.y * h, w, h);
  o << "<div class=\"shot\"><img alt=\"" << caption << "\" src=\"" << png_data_uri(img)
    << "\"><span class=\"mark\" style=\"" << style << "\"></span><small>" << caption << "</small></div>";
}

void diagnosis_html(std::ostringstream& o, const StepResult& s, bool open) {
  const PixelDiagnosis& d = *s.diagnosis;
  static const char* kChannel[] = {"R", "G", "B", "A"};
  o << "<div class=\"diag\"><div>";
  if (!s.reference.empty()) {
    marked_image(o, s.reference, d.pixel, "reference");
    marked_image(o, s.driver, d.pixel, "driver");
    marked_image(o, s.difference, d.pixel, "difference");
  }
  if (!d.block_map.empty() && !d.blocks.empty()) {  // the slice of the block at fault, that block outlined
    const BlockRef& b = d.blocks.front().block;
    const double w = 100.0 / d.block_map.width(), h = 100.0 / d.block_map.height();
    char style[160];
    std::snprintf(style, sizeof style, "left:%.3f%%;top:%.3f%%;width:%.3f%%;height:%.3f%%", b.bx * 4 * w, b.by * 4 * h,
                  std::min(4.0, double(d.block_map.width()) - b.bx * 4) * w,
                  std::min(4.0, double(d.block_map.height()) - b.by * 4) * h);
    o << "<div class=\"shot\"><img alt=\"per-block error of slice " << d.block_map_slice << "\" src=\""
      << png_data_uri(d.block_map) << "\"><span class=\"mark\" style=\"" << style
      << "\"></span><small>per-block error, slice " << d.block_map_slice << "</small></div>";
  }
  o << "</div><div class=\"side\">";
  const int gl_y = s.reference.empty() ? -1 : s.reference.height() - 1 - int(d.pixel.y);
  o << "<p><b>Worst pixel (" << d.pixel.x << ", " << d.pixel.y << ")</b> <small>(row 0 at the top"
    << (gl_y >= 0 ? "; GL (" + std::to_string(d.pixel.x) + ", " + std::to_string(gl_y) + ")" : std::string())
    << ")</small>, channel " << kChannel[d.pixel.channel & 3] << ": reference " << rgba(d.reference) << ", driver "
    << rgba(d.driver) << ", difference <b>" << d.pixel.difference << " LSB</b>.</p>\n";
  if (!d.blocks.empty()) {
    o << "<p>Blocks the pixel's samples read, by their share of the error: ";
    for (size_t i = 0; i < std::min<size_t>(d.blocks.size(), 4); ++i)
      o << (i ? ", " : "") << (i == 0 ? "<b>" : "") << "group " << d.blocks[i].block.group << " block "
        << block_text(d.blocks[i].block) << (i == 0 ? "</b>" : "") << " <small>(" << d.blocks[i].samples << " samples, "
        << compare::format_number(d.blocks[i].weight, 2) << ")</small>";
    if (d.blocks.size() > 4) o << " and " << d.blocks.size() - 4 << " more";
    o << ".";
    if (!d.block_command.empty()) o << "</p><p>Open it: <code>" << esc(d.block_command) << "</code>";
    o << "</p>\n";
  }
  o << "</div></div>\n";
  if (d.final_colour[0] != d.reference[0] || d.final_colour[1] != d.reference[1] ||
      d.final_colour[2] != d.reference[2] || d.final_colour[3] != d.reference[3])
    o << "<p><small>The trace follows llvmpipe's arithmetic (reference/trace.h); this run's reference model "
         "rendered the pixel as "
      << rgba(d.reference) << ", the trace as " << rgba(d.final_colour) << ".</small></p>\n";
  o << "<details" << (open ? " open" : "") << "><summary>Trace of the reference pixel: " << d.samples.size()
    << " samples back to front; final " << rgba(d.final_colour) << ", from the original voxels "
    << rgba(d.original_colour)
    << "</summary>\n<div class=\"scroll\"><table class=\"trace\"><tr><th>slice</th><th>v (x, y, z)</th>"
       "<th>block</th><th>value</th><th>original</th><th>TF RGBA</th><th>dst RGBA</th><th>contribution</th></tr>\n";
  for (const DiagnosisSample& r : d.samples) {
    const bool hit = r.contribution != std::array<int32_t, 4>{};
    const bool named = !d.blocks.empty() && r.block.bx == d.blocks[0].block.bx && r.block.by == d.blocks[0].block.by &&
                       r.block.z == d.blocks[0].block.z;
    char v[64], val[32], ov[32];
    std::snprintf(v, sizeof v, "%.4f %.4f %.4f", r.v[0], r.v[1], r.v[2]);
    std::snprintf(val, sizeof val, "%.2f", r.value);
    std::snprintf(ov, sizeof ov, "%.2f", r.original_value);
    o << "<tr" << (hit ? " class=\"hit\"" : "") << "><td>" << r.slice << "</td><td>" << v << "</td><td>"
      << (named ? "<b>" : "") << block_text(r.block) << (named ? "</b>" : "") << "</td><td>" << val << "</td><td>" << ov
      << "</td><td>" << rgba(r.tf) << "</td><td>" << rgba(r.dst) << "</td><td>" << signed_rgba(r.contribution)
      << "</td></tr>\n";
  }
  o << "</table></div><small>value, original: what the transfer function is looked up at (0..255), from the rendered "
       "texels and from the original voxels; contribution: the final colour minus the final colour with this sample "
       "alone original; bold: the first block named above.</small></details>\n";
}

// A stage check's block (the frame's decode check names the first block the driver holds otherwise), with
// the command that opens it in the case's container when one was written.
std::string stage_block(const SuiteResult& r, const CaseResult& c, const StageCheck& s) {
  if (!s.block) return "";
  std::string out = "<br>block " + std::to_string(s.block->group) + " " + block_text(*s.block);
  std::string file;
  for (const StepResult& st : c.steps)
    if (st.diagnosis && !st.diagnosis->container.empty()) file = st.diagnosis->container;
  if (!file.empty() && c.frame) {
    DecodeProfile profile = c.frame->encode_profile;
    if (c.frame->reference_profile)
      profile = *c.frame->reference_profile;
    else
      for (const reference::DriverModel& m : reference::kDriverModels)
        if (m.name == r.reference_model) profile = m.decode;
    out += ": <code>" + esc(block_command(file, *s.block, profile)) + "</code>";
  }
  return out;
}

void failing_case_html(std::ostringstream& o, const SuiteResult& r, size_t run, const CaseResult& c, bool many) {
  o << "<div class=\"case\" id=\"" << anchor(run, c.name) << "\"><h3>" << esc(c.name)
    << (many ? " <small>on " + esc(matrix_column(r)) + "</small>" : "") << " <span class=\"chip "
    << to_string(c.verdict) << "\">" << esc(verdict_text(c)) << " at " << esc(stage_name(c.first_stage)) << "</span>"
    << (outcome_text(c).empty() ? "" : " <span class=\"chip none\">" + esc(outcome_text(c)) + "</span>")
    << "</h3>\n<p><small>" << esc(c.message) << "</small></p>\n";
  c.defects.for_each([&](const reference::DriverDefect& d) {
    o << "<p><b>Known defect " << esc(d.name) << "</b> (" << esc(d.driver) << ", measured on " << esc(d.measured_on)
      << "): " << esc(d.summary) << ".<br><small>Cause: " << esc(d.cause) << ". Model: " << esc(d.model)
      << ".</small></p>\n";
  });
  if (c.kind == Case::Kind::Frame && (c.verdict == CaseVerdict::Failed || c.verdict == CaseVerdict::KnownDefect))
    o << "<p>Reduce it to a reproducer for a bug report (docs/reduce.md): <code>" << esc(reduce_command(r, c))
      << "</code></p>\n";
  if (!c.stages.empty()) {
    o << "<ul class=\"stages\">";
    for (const StageCheck& s : c.stages)
      o << "<li>" << esc(stage_name(s.stage)) << " (probe " << esc(s.probe) << "): "
        << (s.exact           ? "matches"
            : s.within_bounds ? "<b>differs, within bounds</b>"
                              : "<b>differs</b>")
        << " <small>" << esc(s.detail) << "</small>" << stage_block(r, c, s) << "</li>";
    o << "</ul>\n";
  }
  bool first = true;
  for (const StepResult& s : c.steps) {
    if (!s.differing_pixels) continue;
    o << "<h4>Step " << s.step << ": " << s.differing_pixels << " differing pixels, max "
      << compare::format_number(s.metrics.max.error) << " LSB, RMSE " << compare::format_number(s.metrics.rmse)
      << ", PSNR " << compare::format_number(s.metrics.psnr) << " dB</h4>\n";
    if (s.diagnosis) diagnosis_html(o, s, first);
    first = false;
  }
  o << "</div>\n";
}

void matrix_html(std::ostringstream& o, std::span<const SuiteResult> runs) {
  // Rows in the order formats first appear (raw, pvtc, epvtc, epvtc-thesis as the suites list them), probes
  // last; per row and run the verdict counts, coloured by the worst.
  std::vector<std::pair<std::string, std::string>> rows;
  std::map<std::pair<std::string, std::string>, std::vector<std::vector<std::pair<size_t, const CaseResult*>>>> cells;
  for (int probes = 0; probes < 2; ++probes)
    for (size_t k = 0; k < runs.size(); ++k)
      for (const CaseResult& c : runs[k].cases) {
        if ((c.kind == Case::Kind::Probe) != bool(probes)) continue;
        const std::pair<std::string, std::string> key{matrix_format(c), matrix_parameter(c)};
        auto [it, fresh] = cells.try_emplace(key, runs.size());
        if (fresh) rows.push_back(key);
        it->second[k].push_back({k, &c});
      }
  const auto rank = [](const std::string& f) {
    static const char* kOrder[] = {"raw", "pvtc", "epvtc", "epvtc-thesis"};
    for (size_t i = 0; i < std::size(kOrder); ++i)
      if (f == kOrder[i]) return int(i);
    return f == "probe" ? 5 : 4;
  };
  std::stable_sort(rows.begin(), rows.end(),
                   [&](const auto& a, const auto& b) { return rank(a.first) < rank(b.first); });
  o << "<div class=\"scroll\"><table class=\"matrix\"><tr><th>format</th><th>parameter</th>";
  for (const SuiteResult& r : runs)
    o << "<th>" << esc(matrix_column(r)) << "<br><small>reference " << esc(r.reference_model) << "</small></th>";
  o << "</tr>\n";
  for (const auto& key : rows) {
    o << "<tr><th>" << esc(key.first) << "</th><td>" << esc(key.second) << "</td>";
    for (const auto& cell : cells.at(key)) {
      if (cell.empty()) {
        o << "<td class=\"cell none\">-</td>";
        continue;
      }
      size_t n[4] = {0, 0, 0, 0};
      const CaseResult* worst = cell.front().second;
      size_t worst_run = cell.front().first;
      std::string names;
      for (const auto& [k, c] : cell) {
        ++n[severity(c->verdict)];
        if (severity(c->verdict) > severity(worst->verdict)) worst = c, worst_run = k;
        names += (names.empty() ? "" : ", ") + c->name;
      }
      o << "<td class=\"cell " << to_string(worst->verdict) << "\" title=\"" << esc(names) << "\">";
      const bool link = shown_in_full(*worst);
      if (link) o << "<a href=\"#" << anchor(worst_run, worst->name) << "\">";
      const char* label[] = {"bit-exact", "within bounds", "known defect", "failed"};
      bool first = true;
      for (int v = 3; v >= 0; --v)
        if (n[v]) {
          o << (first ? "" : ", ") << (v >= 2 ? "<b>" : "") << n[v] << " " << label[v] << (v >= 2 ? "</b>" : "");
          if (v >= 2 && severity(worst->verdict) == v && worst->first_stage != reference::Stage::None)
            o << " <small>at " << esc(stage_name(worst->first_stage)) << "</small>";
          first = false;
        }
      if (link) o << "</a>";
      o << "</td>";
    }
    o << "</tr>\n";
  }
  o << "</table></div>\n";
}

}  // namespace

std::string matrix_format(const CaseResult& c) {
  if (c.kind == Case::Kind::Probe) return "probe";
  if (!c.frame) return "frame";
  std::string f(to_string(c.frame->format));
  if (c.frame->format == Format::EPVTC && c.frame->ccc == CccFormula::Thesis) f += "-thesis";
  return f;
}

std::string matrix_parameter(const CaseResult& c) {
  if (c.kind == Case::Kind::Probe) return "stage probes";  // one row: the cell's title names them
  if (!c.frame) return c.name;
  return c.frame->dataset + " " + c.frame->size.to_string();
}

std::string matrix_column(const SuiteResult& r) {
  std::string d = r.driver;
  if (d.rfind("gl: ", 0) == 0) d = d.substr(4);
  d = d.substr(0, d.find_first_of(" (,"));
  if (d.empty()) d = r.driver;
  if (!r.reference_profile.empty()) d += ", decode " + r.reference_profile;
  return d;
}

std::string to_html(const SuiteResult& r) { return to_html(std::span<const SuiteResult>(&r, 1)); }

std::string to_html(std::span<const SuiteResult> runs) {
  std::ostringstream o;
  std::string suites;
  size_t total = 0, failed = 0, bounded = 0, defects = 0, expected = 0, unexpected = 0, fresh = 0;
  bool passed = true, listed = false;
  for (const SuiteResult& r : runs) {
    if (suites.find(r.suite) == std::string::npos) suites += (suites.empty() ? "" : ", ") + r.suite;
    total += r.cases.size();
    failed += r.count(CaseVerdict::Failed);
    bounded += r.count(CaseVerdict::WithinBounds);
    defects += r.count(CaseVerdict::KnownDefect);
    expected += r.count(Outcome::Expected);
    unexpected += r.count(Outcome::UnexpectedPass);
    fresh += r.count(Outcome::NewFailure);
    passed = passed && r.passed();
    listed = listed || !r.fails_list.empty();
  }
  const bool many = runs.size() > 1;
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>pvtc conformance: " << esc(suites)
    << "</title>\n<style>" << kStyle << "</style></head><body>\n";
  o << "<h1>Conformance: " << esc(suites) << " &mdash; <span class=\"" << (passed ? "bit-exact" : "failed") << "\">"
    << (passed ? "PASS" : "FAILURE") << "</span></h1>\n";
  o << "<p>" << total << " cases in " << runs.size() << " run" << (many ? "s" : "") << ": "
    << total - failed - bounded - defects << " bit-exact, " << bounded << " within bounds, <b>" << defects
    << " known defect" << (defects == 1 ? "" : "s") << "</b>, <b>" << failed << " failed</b>.";
  if (listed)
    o << " Against the fails lists: " << expected << " expected, <b>" << fresh << " new failure"
      << (fresh == 1 ? "" : "s") << "</b>, <b>" << unexpected << " unexpected pass" << (unexpected == 1 ? "" : "es")
      << "</b>.";
  o << "</p>\n<ul>";
  for (const SuiteResult& r : runs)
    o << "<li title=\"" << esc(r.identification) << "\"><b>" << esc(matrix_column(r)) << "</b>: " << esc(r.driver)
      << "; reference: driver model <b>" << esc(r.reference_model) << "</b>"
      << (r.reference_profile.empty() ? "" : ", decode profile <b>" + esc(r.reference_profile) + "</b> forced") << "; "
      << r.count(CaseVerdict::Failed) << " of " << r.cases.size() << " failed, " << r.count(CaseVerdict::KnownDefect)
      << " known defects, " << compare::format_number(r.seconds, 3) << " s"
      << (r.fails_list.empty() ? "" : "; fails list " + esc(r.fails_list)) << "</li>";
  o << "</ul>\n<h2>Summary</h2>\n";
  matrix_html(o, runs);
  if (runs.size() == 1 && !runs[0].description.empty())
    o << "<p><small>" << esc(runs[0].description) << "</small></p>\n";

  if (failed || defects || unexpected) {
    o << "<h2>Failing cases and known defects</h2>\n";
    for (int pass = 0; pass < 3; ++pass)  // failed first, then known defects, then unexpected passes
      for (size_t k = 0; k < runs.size(); ++k)
        for (const CaseResult& c : runs[k].cases)
          if (shown_in_full(c) && (pass == 0   ? c.verdict == CaseVerdict::Failed
                                   : pass == 1 ? c.verdict == CaseVerdict::KnownDefect
                                               : c.outcome == Outcome::UnexpectedPass))
            failing_case_html(o, runs[k], k, c, many);
  }

  o << "<h2 id=\"all-cases\">All cases</h2>\n<div class=\"scroll\"><table class=\"all\"><tr>"
    << (many ? "<th>run</th>" : "") << "<th>case</th><th>verdict</th>"
    << "<th>first differing stage</th><th>details</th><th>reference</th><th>driver</th><th>difference</th></tr>\n";
  std::vector<std::pair<size_t, const CaseResult*>> order;
  for (size_t k = 0; k < runs.size(); ++k)
    for (const CaseResult& c : runs[k].cases) order.push_back({k, &c});
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
    return severity(a.second->verdict) > severity(b.second->verdict);
  });
  for (const auto& [k, cp] : order) {
    const CaseResult& c = *cp;
    const std::string v(to_string(c.verdict));
    const std::string words =
        verdict_text(c) + (outcome_text(c).empty() ? "" : "<br><small>" + esc(outcome_text(c)) + "</small>");
    const size_t rows = std::max<size_t>(1, c.steps.size());
    for (size_t i = 0; i < rows; ++i) {
      o << "<tr class=\"" << v << "\">";
      if (i == 0) {
        const std::string span = "<td rowspan=\"" + std::to_string(rows) + "\">";
        if (many) o << span << esc(matrix_column(runs[k])) << "</td>";
        const bool link = shown_in_full(c);
        o << span << "<b>" << (link ? "<a href=\"#" + anchor(k, c.name) + "\">" : "") << esc(c.name)
          << (link ? "</a>" : "") << "</b><br><small>" << esc(c.description) << "</small></td>" << span << words
          << "</td>" << span << esc(stage_name(c.first_stage)) << "</td>";
      }
      o << "<td>";
      if (i == 0) o << esc(c.message);
      if (i < c.steps.size()) {
        const StepResult& s = c.steps[i];
        o << "<br>step " << s.step << ": max " << compare::format_number(s.metrics.max.error) << " LSB, RMSE "
          << compare::format_number(s.metrics.rmse) << ", PSNR " << compare::format_number(s.metrics.psnr) << " dB, "
          << s.differing_pixels << " differing pixels";
        if (s.diagnosis)
          o << "; worst pixel (" << s.diagnosis->pixel.x << ", " << s.diagnosis->pixel.y << ")"
            << (s.diagnosis->blocks.empty() ? "" : ", block " + block_text(s.diagnosis->blocks[0].block));
      }
      if (i == 0 && c.probe) {
        o << "<ul>";
        for (const gpu::ProbeCase& p : c.probe->cases)
          o << "<li>" << ("[" + std::string(gpu::to_string(p.role)) + "] ") << esc(p.name) << ": " << p.mismatches
            << " of " << p.samples << " differ, max " << p.max_abs_diff << " LSB</li>";
        o << "</ul>";
      }
      o << "</td>";
      if (i < c.steps.size() && !c.steps[i].reference.empty()) {
        const StepResult& s = c.steps[i];
        for (const compare::Image* img : {&s.reference, &s.driver, &s.difference})
          o << "<td><img alt=\"\" src=\"" << png_data_uri(*img) << "\"></td>";
      } else {
        o << "<td></td><td></td><td></td>";
      }
      o << "</tr>\n";
    }
  }
  o << "</table></div>\n<p><small>Difference: compare/ heat map, black = identical, blue &le; 1 LSB, cyan &le; 2, "
       "green "
       "&le; 4, yellow &le; 8, orange &le; 16, red &le; 32, white above. The magenta square marks the worst pixel."
       "</small></p>\n</body></html>\n";
  return o.str();
}

}  // namespace pvtc::conform
