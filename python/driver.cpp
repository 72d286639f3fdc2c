// pvtc.probe() (`pvtc probe --json`) and pvtc.conform() (`pvtc conform --json`): the driver probes and the
// conformance suites on this machine's OpenGL driver, through gpu/ and conform/.
#include <optional>

#include <pybind11/stl.h>

#include "codec/profile.h"
#include "conform/report.h"
#include "conform/runner.h"
#include "conform/suite.h"
#include "conform_gl/gl_backend.h"
#include "gpu/context.h"
#include "gpu/probe.h"
#include "gpu/probe_report.h"
#include "python/bindings.h"
#include "reference/driver_model.h"
#include "util/error.h"

namespace pvtc::python {
namespace {

py::object probe(const std::vector<std::string>& names, uint32_t samples, uint64_t seed, int device,
                 const std::string& driver) {
  std::vector<const gpu::ProbeInfo*> chosen;
  for (const auto& n : names) {
    const gpu::ProbeInfo* p = gpu::find_probe(n);
    if (!p) {
      std::string all;
      for (const auto& q : gpu::probes()) all += (all.empty() ? "" : ", ") + std::string(q.name);
      throw UsageError("unknown probe '" + n + "' (probes: " + all + ")");
    }
    chosen.push_back(p);
  }
  if (chosen.empty())
    for (const auto& p : gpu::probes()) chosen.push_back(&p);
  if (samples < 1 || samples > (1u << 22)) throw UsageError("samples must be in 1..4194304");
  std::string report;
  {
    py::gil_scoped_release unlocked;
    gpu::ContextOptions opt;
    opt.device = device;
    opt.driver = gpu::parse_mesa_driver(driver);
    gpu::GlContext ctx(opt);
    gpu::ProbeOptions po;
    po.samples = samples;
    po.seed = seed;
    std::vector<gpu::ProbeResult> results;
    for (const auto* p : chosen) results.push_back(p->run(ctx, po));
    report = gpu::probe_report_json(ctx.info(), results);
  }
  return json_to_python(report);
}

py::object conform(const std::string& suite_name, const std::string& filter,
                   const std::optional<std::string>& reference_profile, int device,
                   const std::optional<std::string>& report_dir, const std::string& driver,
                   const std::optional<std::string>& reference_model) {
  conform::RunOptions opt;
  opt.suite_option = suite_name;
  opt.driver_option = driver;
  opt.filter = filter;
  if (reference_model) opt.reference_model = reference::driver_model(*reference_model);
  gpu::ContextOptions copt;
  copt.device = device;
  copt.driver = gpu::parse_mesa_driver(driver);
  if (reference_profile) opt.reference_profile = profile(*reference_profile, "reference_profile");
  std::string report;
  {
    py::gil_scoped_release unlocked;
    const conform::Suite suite = conform::resolve_suite(suite_name, conform::default_suite_dir());
    const auto gl = conform_gl::make_backend(copt);
    const conform::SuiteResult r = conform::run_suite(suite, *gl, opt);
    if (r.cases.empty()) throw UsageError("filter '" + filter + "' matches no case of suite " + suite.name);
    if (report_dir) conform::write_reports(*report_dir, r);
    report = conform::to_json(r);
  }
  return json_to_python(report);
}

}  // namespace

void register_driver(py::module_& m) {
  m.def("probe", &probe, py::arg("probes") = std::vector<std::string>{}, py::arg("samples") = 65536u,
        py::arg("seed") = 1u, py::arg("device") = -1, py::arg("driver") = "auto",
        "Runs the driver probes (all, or those named) on an OpenGL context and returns the report of "
        "`pvtc probe --json` as a dict: per probe and case, samples, mismatches and the worst one; per stage "
        "the model matched, the driver model identified; passed. driver: auto, llvmpipe or softpipe.");
  m.def("conform", &conform, py::arg("suite") = "default", py::arg("filter") = "",
        py::arg("reference_profile") = py::none(), py::arg("device") = -1, py::arg("report") = py::none(),
        py::arg("driver") = "auto", py::arg("reference_model") = py::none(),
        "Runs a conformance suite (a name in data/suites or a JSON file) on the OpenGL driver against the CPU "
        "reference and returns the result of `pvtc conform --json` as a dict; report= a directory for "
        "result.json, junit.xml and report.html. filter: a glob on case names. driver: auto, llvmpipe or softpipe; "
        "reference_model: the driver model the reference follows (default: the one the probes identify).");
}

}  // namespace pvtc::python
