#include "conform/reduce.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>

#include "conform/diagnosis.h"
#include "reference/filter_bounds.h"
#include "reference/output_conversion.h"
#include "reference/renderer.h"
#include "reference/trace.h"

namespace pvtc::conform {

std::string Symptom::to_string() const {
  std::string s(conform::to_string(verdict));
  if (verdict == CaseVerdict::KnownDefect) s += " " + defects.names();
  if (stage != reference::Stage::None) s += " at " + std::string(reference::to_string(stage));
  return s;
}

Symptom symptom_of(const CaseResult& r) { return {r.verdict, r.first_stage, r.defects}; }

namespace {

// The case with its voxels in memory: the size and steps are the animation's.
FrameCase with_voxels(FrameCase c, Animation a) {
  c.size = a.extent;
  c.steps = a.step_count();
  c.dataset = "data";
  c.data.clear();
  c.animation = std::make_shared<const Animation>(std::move(a));
  return c;
}

// n voxels of axis `axis` from `lo`, every step.
Animation crop(const Animation& a, int axis, uint32_t lo, uint32_t n) {
  Animation out;
  out.spacing = a.spacing;
  out.range = a.range;
  out.extent = a.extent;
  uint32_t* dim = axis == 0 ? &out.extent.x : axis == 1 ? &out.extent.y : &out.extent.z;
  *dim = n;
  for (const auto& step : a.steps) {
    std::vector<uint8_t> v(out.extent.voxels());
    for (uint32_t z = 0; z < out.extent.z; ++z)
      for (uint32_t y = 0; y < out.extent.y; ++y)
        for (uint32_t x = 0; x < out.extent.x; ++x) {
          const uint32_t sx = x + (axis == 0 ? lo : 0), sy = y + (axis == 1 ? lo : 0), sz = z + (axis == 2 ? lo : 0);
          v[(size_t(z) * out.extent.y + y) * out.extent.x + x] = step[(size_t(sz) * a.extent.y + sy) * a.extent.x + sx];
        }
    out.steps.push_back(std::move(v));
  }
  return out;
}

Animation only_steps(const Animation& a, uint32_t first, uint32_t count) {
  Animation out = a;
  out.steps.assign(a.steps.begin() + first, a.steps.begin() + first + count);
  return out;
}

std::string size_text(const FrameCase& c) {
  return c.size.to_string() + ", " + std::to_string(c.drawn_width()) + "x" + std::to_string(c.drawn_height()) +
         " pixels";
}

class Reducer {
 public:
  Reducer(Backend& driver, const reference::DriverModel& model, const ReduceOptions& opt)
      : driver_(driver), model_(model), opt_(opt) {}

  std::optional<CaseResult> run(const FrameCase& c) {
    if (runs_ >= opt_.max_runs) return std::nullopt;
    report(opt_.progress, "reduce", runs_, opt_.max_runs);
    ++runs_;
    try {
      return run_frame(c, driver_, model_);
    } catch (const std::exception&) {
      return std::nullopt;  // a candidate the renderers refuse (e.g. too large for a float framebuffer)
    }
  }

  // Whether `cand` still shows the symptom; if so it becomes the current case.
  bool keep(const FrameCase& cand, const std::string& what) {
    std::optional<CaseResult> r = run(cand);
    if (!r || symptom_of(*r) != want_) return false;
    cur_ = cand;
    last_ = std::move(*r);
    const std::string line = what + " -> " + size_text(cur_);
    steps_.push_back(line);
    if (opt_.log) opt_.log(line);
    return true;
  }

  void start(const FrameCase& c, const Symptom& want, CaseResult first) {
    cur_ = c;
    want_ = want;
    last_ = std::move(first);
  }

  // One rendered step: the first that differs, and only its group's steps (or only it).
  void steps() {
    size_t first = 0;
    while (first < last_.steps.size() && last_.steps[first].differing_pixels == 0) ++first;
    if (first == last_.steps.size()) first = 0;
    const uint32_t t = cur_.render_steps[first];
    const Animation& a = *cur_.animation;
    FrameCase one = with_voxels(cur_, only_steps(a, t, 1));
    one.render_steps = {0};
    if (a.step_count() > 1 && keep(one, "the one step " + std::to_string(t))) return;
    const uint32_t spg = format_info(cur_.format).steps_per_group;
    if (spg > 1) {
      const uint32_t g0 = group_of_step(cur_.format, t) * spg, n = std::min(spg, a.step_count() - g0);
      FrameCase group = with_voxels(cur_, only_steps(a, g0, n));
      group.render_steps = {t - g0};
      if (n < a.step_count() && keep(group, "the steps of group " + std::to_string(g0 / spg))) return;
    }
    if (cur_.render_steps.size() > 1) {
      FrameCase c = cur_;
      c.render_steps = {t};
      keep(c, "step " + std::to_string(t) + " rendered");
    }
  }

  // Each axis: the smallest power of two that keeps the symptom (cropped at the start, the middle or the
  // end), then a bisection between it and the one below.
  void extent() {
    for (int axis = 0; axis < 3; ++axis) {
      static const char* names[] = {"x", "y", "z"};
      const auto length = [&] { return axis == 0 ? cur_.size.x : axis == 1 ? cur_.size.y : cur_.size.z; };
      const auto try_length = [&](uint32_t n) {
        const uint32_t x = length();
        std::vector<uint32_t> starts{0, (x - n) / 2, x - n};
        starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
        for (uint32_t lo : starts)
          if (keep(with_voxels(cur_, crop(*cur_.animation, axis, lo, n)),
                   std::string(names[axis]) + " cropped to " + std::to_string(n) + " from " + std::to_string(lo)))
            return true;
        return false;
      };
      uint32_t bad = 0, good = length();
      for (uint32_t n = 1; n < good; n *= 2) {
        if (try_length(n)) {
          good = n;
          break;
        }
        bad = n;
      }
      while (good - bad > 1 && good == length()) {
        const uint32_t mid = bad + (good - bad) / 2;
        if (try_length(mid))
          good = mid;
        else
          bad = mid;
      }
    }
  }

  void view() {
    FrameCase c = cur_;
    if (cur_.rotate != std::array<double, 3>{0, 0, 0}) {
      c.rotate = {0, 0, 0};
      if (!keep(c, "rotation 0, 0, 0"))
        for (int a = 0; a < 3; ++a) {
          c = cur_;
          if (c.rotate[size_t(a)] == 0) continue;
          c.rotate[size_t(a)] = 0;
          keep(c, "rotation about " + std::string(1, char('X' + a)) + " 0");
        }
      for (double step : {45.0, 15.0, 5.0, 1.0})
        for (int a = 0; a < 3; ++a) {
          c = cur_;
          const double r = std::round(c.rotate[size_t(a)] / step) * step;
          if (r == c.rotate[size_t(a)]) continue;
          c.rotate[size_t(a)] = r;
          char buf[64];
          std::snprintf(buf, sizeof buf, "rotation about %c %g", char('X' + a), r);
          keep(c, buf);
        }
    }
    if (cur_.scale != 1.0) {
      c = cur_;
      c.scale = 1.0;
      keep(c, "scale 1");
    }
  }

  void slices() {
    const uint32_t n = cur_.slice_count();
    for (uint32_t k : {1u, 2u, 3u, 4u, 6u, 8u, 12u, 16u, 24u, 32u, 48u, 64u, 96u, 128u}) {
      if (k >= n) break;
      FrameCase c = cur_;
      c.slices = k;
      if (keep(c, std::to_string(k) + " slices")) return;
    }
  }

  // A region of the view around the worst differing pixel (the view stays framed as before, so the region's
  // pixels sample the same rays), the smallest that keeps the symptom; else a smaller viewport.
  void viewport() {
    const StepResult* s = nullptr;
    for (const StepResult& st : last_.steps)
      if (st.differing_pixels && !s) s = &st;
    const uint32_t w = cur_.drawn_width(), h = cur_.drawn_height();
    if (s) {
      const std::optional<WorstPixel> worst = worst_pixel(s->reference, s->driver);
      const uint32_t cx = cur_.region[0] + (worst ? worst->x : 0), cy = cur_.region[1] + (worst ? worst->y : 0);
      for (uint32_t n : {1u, 2u, 4u, 8u}) {
        if (n * n >= w * h) break;
        const uint32_t rw = std::min(n, cur_.width), rh = std::min(n, cur_.height);
        FrameCase c = cur_;
        c.region = {std::min(cx >= n / 2 ? cx - n / 2 : 0, cur_.width - rw),
                    std::min(cy >= n / 2 ? cy - n / 2 : 0, cur_.height - rh), rw, rh};
        if (keep(c, "region " + std::to_string(rw) + "x" + std::to_string(rh) + " at " + std::to_string(c.region[0]) +
                        "," + std::to_string(c.region[1]) + " of the " + std::to_string(cur_.width) + "x" +
                        std::to_string(cur_.height) + " view"))
          return;
      }
    }
    if (cur_.region[2]) return;
    const uint32_t sizes[][2] = {{1, 1}, {2, 2}, {4, 4}, {8, 8}, {16, 16}, {32, 32}, {64, 64}};
    for (const auto& sz : sizes) {
      if (sz[0] > cur_.width || sz[1] > cur_.height || sz[0] * sz[1] >= cur_.width * cur_.height) continue;
      FrameCase c = cur_;
      c.width = sz[0], c.height = sz[1];
      if (keep(c, "viewport " + std::to_string(sz[0]) + "x" + std::to_string(sz[1]))) return;
    }
  }

  // Runs of voxels set to 0 (every step), halves first, then finer: what the symptom does not need.
  void contents() {
    const size_t n = cur_.animation->extent.voxels();
    for (size_t parts = 2; parts <= 64 && parts <= n; parts *= 2)
      for (size_t p = 0; p < parts; ++p) {
        const size_t lo = n * p / parts, hi = n * (p + 1) / parts;
        Animation a = *cur_.animation;
        bool any = false;
        for (auto& step : a.steps)
          for (size_t i = lo; i < hi; ++i) {
            any = any || step[i] != 0;
            step[i] = 0;
          }
        if (any)
          keep(with_voxels(cur_, std::move(a)),
               "voxels " + std::to_string(lo) + ".." + std::to_string(hi - 1) + " zeroed");
      }
  }

  void count(uint32_t runs) { runs_ += runs; }
  const FrameCase& current() const { return cur_; }
  const CaseResult& last() const { return last_; }
  std::vector<std::string>& kept() { return steps_; }
  uint32_t runs() const { return runs_; }

 private:
  Backend& driver_;
  reference::DriverModel model_;
  ReduceOptions opt_;
  Symptom want_;
  FrameCase cur_;
  CaseResult last_;
  std::vector<std::string> steps_;
  uint32_t runs_ = 0;
};

uint32_t bits_of(float f) {
  uint32_t u;
  std::memcpy(&u, &f, 4);
  return u;
}
float float_of(uint32_t u) {
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// The differing pixels of the reduced case's step, and for a filter-stage finding on a raw volume the
// fetches whose results differ, read out of the driver's shader (reference::SliceReadout) and set against the
// model without the defects.
void gather(ReduceResult& out, Backend& driver) {
  const FrameCase& c = out.reduced;
  const StepResult& s = out.result.steps.front();
  for (int y = 0; y < s.reference.height(); ++y)
    for (int x = 0; x < s.reference.width(); ++x) {
      PixelValues p;
      p.x = uint32_t(x), p.y = uint32_t(y);
      for (int ch = 0; ch < 4; ++ch) {
        p.expected[size_t(ch)] = uint8_t(s.reference.at(x, y, ch));
        p.actual[size_t(ch)] = uint8_t(s.driver.at(x, y, ch));
      }
      if (p.expected != p.actual) out.pixels.push_back(p);
    }
  if (c.format != Format::Raw || out.symptom.stage != reference::Stage::Filter) return;
  const Animation& a = *c.animation;
  const uint32_t step = c.render_steps.front();
  const reference::Scene scene = case_scene(c, a, step);
  const reference::DriverModel clean = out.model.without(out.symptom.defects);
  const reference::FrameVolume volume = reference::frame_volume_raw(a.extent, a.step(step));
  const reference::TextureView view{a.step(step).data(), 1, a.extent.x, a.extent.y, a.extent.z};
  for (const PixelValues& p : out.pixels) {
    const uint32_t py = scene.height - 1 - p.y;  // GL's row order
    const auto readout = driver.readout(scene, c.format, a.extent, a.step(step), 0, p.x, py);
    if (readout.empty()) return;  // the driver cannot say
    const reference::PixelTrace trace = reference::trace_pixel(scene, volume, p.x, py, {}, clean);
    for (const reference::TraceSample& t : trace.samples) {
      if (t.slice >= readout.size() || !readout[t.slice].inside()) continue;
      const uint32_t got = readout[t.slice].bits[reference::kReadValue];
      if (got == bits_of(t.value)) continue;
      FetchValues f;
      f.x = p.x, f.y = p.y, f.slice = t.slice;
      for (int i = 0; i < 3; ++i) f.coordinate[size_t(i)] = float_of(readout[t.slice].bits[reference::kReadTx + i]);
      for (size_t i = 0; i < 8; ++i) f.taps[i] = t.taps[i];
      f.actual = reference::unorm8_from_float(float_of(got));
      f.expected = reference::unorm8_from_float(t.value);
      const reference::FilterBounds b = reference::linear_filter_bounds(
          view, 3, f.coordinate[0], f.coordinate[1], f.coordinate[2], 0, reference::Wrap::ClampToEdge);
      f.low = uint8_t(std::clamp(b.lo[0], 0, 255));
      f.high = uint8_t(std::clamp(b.hi[0], 0, 255));
      out.fetches.push_back(f);
    }
  }
}

}  // namespace

ReduceResult reduce_case(const FrameCase& c, Backend& driver, const reference::DriverModel& model,
                         const ReduceOptions& opt) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  ReduceResult out;
  out.model = model;
  out.original = c;
  Reducer r(driver, model, opt);
  const FrameCase start = with_voxels(c, case_animation(c));
  // The original twice, errors propagating: its symptom, and whether the driver draws it the same again.
  std::optional<CaseResult> first = run_frame(start, driver, model), second = run_frame(start, driver, model);
  r.count(2);
  out.symptom = symptom_of(*first);
  out.runs = r.runs();
  const auto finish = [&] {
    out.seconds = std::chrono::duration<double>(clock::now() - t0).count();
    return out;
  };
  if (out.symptom.passes()) {
    out.status = ReduceStatus::Passes;
    out.message = "the case is " + std::string(to_string(first->verdict)) + " on this driver: nothing to reduce (" +
                  first->message + ")";
    return finish();
  }
  bool same = symptom_of(*second) == out.symptom && first->steps.size() == second->steps.size();
  for (size_t i = 0; same && i < first->steps.size(); ++i) {
    const auto a = first->steps[i].driver.samples(), b = second->steps[i].driver.samples();
    same = std::equal(a.begin(), a.end(), b.begin(), b.end());
  }
  if (!same) {
    out.status = ReduceStatus::NotDeterministic;
    out.message =
        "two runs of the case on this driver drew different frames (or differed in verdict): the case "
        "is not deterministic, and a reduction of it would not be either; nothing reduced";
    return finish();
  }
  r.start(start, out.symptom, std::move(*first));
  r.steps();
  r.extent();
  r.view();
  r.slices();
  r.viewport();
  r.contents();
  r.extent();  // a smaller view and fewer slices can let the volume shrink further, and the other way round
  r.slices();
  r.viewport();
  out.reduced = r.current();
  out.result = r.last();
  out.steps = r.kept();
  out.status = ReduceStatus::Reduced;
  gather(out, driver);
  out.runs = r.runs();
  report(opt.progress, "reduce", opt.max_runs, opt.max_runs);
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s: %llu voxels, %u pixels, %u slices, %zu differing pixels, %u runs",
                out.symptom.to_string().c_str(), (unsigned long long)out.reduced.size.voxels(),
                out.reduced.drawn_width() * out.reduced.drawn_height(), out.reduced.slice_count(), out.pixels.size(),
                out.runs);
  out.message = buf;
  return finish();
}

}  // namespace pvtc::conform
