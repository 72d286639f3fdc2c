#include "conform/expectations.h"

#include <sstream>

#include "conform/suite.h"
#include "util/error.h"
#include "util/text_file.h"

namespace pvtc::conform {

std::string ExpectedFailure::to_string() const { return known_defect ? "known-defect " + defects.names() : "failed"; }

const ExpectedFailure* FailsList::find(std::string_view case_name) const {
  for (const ExpectedFailure& e : entries)
    if (matches(e.pattern, case_name)) return &e;
  return nullptr;
}

FailsList parse_fails_list(std::string_view text, const std::filesystem::path& source) {
  FailsList list;
  list.source = source;
  std::istringstream in{std::string(text)};
  std::string line;
  for (uint32_t n = 1; std::getline(in, line); ++n) {
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string pattern, what, extra;
    if (!(words >> pattern)) continue;  // blank or a comment
    const auto bad = [&](const std::string& why) {
      return FileError(source, "line " + std::to_string(n) + ": " + why +
                                   " (a line is CASE-OR-GLOB followed by 'failed' or 'known-defect DEFECT...')");
    };
    if (!(words >> what)) throw bad("'" + pattern + "' says nothing of the case");
    ExpectedFailure e;
    e.pattern = pattern;
    e.line = n;
    if (what == "failed") {
      if (words >> extra) throw bad("'failed' takes nothing after it, got '" + extra + "'");
    } else if (what == "known-defect") {
      e.known_defect = true;
      while (words >> extra) {
        const reference::DriverDefect* d = reference::find_defect(extra);
        if (!d) {
          std::string names;
          for (const auto& x : reference::kDriverDefects) names += (names.empty() ? "" : ", ") + std::string(x.name);
          throw bad("unknown defect '" + extra + "' (defects: " + names + ")");
        }
        e.defects.add(d->id);
      }
      if (e.defects.empty()) throw bad("'known-defect' names no defect");
    } else {
      throw bad("unknown expectation '" + what + "'");
    }
    list.entries.push_back(e);
  }
  return list;
}

FailsList load_fails_list(const std::filesystem::path& path) {
  return parse_fails_list(read_text_file(path, "the fails list"), path);
}

bool meets(const CaseResult& c, const ExpectedFailure* e) {
  if (!e) return plain_outcome(c.verdict) == Outcome::Pass;
  if (e->known_defect) return c.verdict == CaseVerdict::KnownDefect && c.defects == e->defects;
  return c.verdict == CaseVerdict::Failed;
}

void apply_fails_list(SuiteResult& r, const FailsList& list) {
  r.fails_list = list.source.string();
  for (CaseResult& c : r.cases) {
    const ExpectedFailure* e = list.find(c.name);
    c.expected = e ? e->to_string() : "";
    const bool passes = plain_outcome(c.verdict) == Outcome::Pass;
    c.outcome = meets(c, e) ? (e ? Outcome::Expected : Outcome::Pass)
                : passes    ? Outcome::UnexpectedPass
                            : Outcome::NewFailure;
  }
}

}  // namespace pvtc::conform
