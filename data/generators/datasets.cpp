#include "data/generators/datasets.h"

#include <atomic>
#include <string>

#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include "data/generators/step_generator.h"
#include "util/checked.h"
#include "util/error.h"

namespace pvtc::data {

namespace {

using Factory = std::unique_ptr<StepGenerator> (*)(Extent3, uint32_t, uint64_t);

struct Entry {
  DatasetInfo info;
  Factory make;
};

const Entry kEntries[] = {
    {{"vortex",
      {128, 128, 128},
      98,
      true,
      "Lamb-Oseen vortex tubes on curved axes that move, stretch, merge and decay; vorticity magnitude"},
     make_vortex},
    {{"jet",
      {104, 129, 129},
      150,
      true,
      "turbulent-jet analogue: a spreading plume along x whose multi-octave fine structure is advected downstream"},
     make_jet},
    {{"head",
      {256, 256, 256},
      1,
      false,
      "static Shepp-Logan-style head phantom: nested ellipsoids, skull, ventricles, mild noise"},
     make_head},
    {{"marschner-lobb",
      {41, 41, 41},
      1,
      false,
      "Marschner-Lobb test signal (f_M = 6, alpha = 0.25) sampled on [-1,1]^3"},
     make_marschner_lobb},
};

const Entry* find_entry(std::string_view name) {
  for (const auto& e : kEntries)
    if (e.info.name == name) return &e;
  return nullptr;
}

}  // namespace

std::span<const DatasetInfo> datasets() {
  static const auto infos = [] {
    std::vector<DatasetInfo> v;
    for (const auto& e : kEntries) v.push_back(e.info);
    return v;
  }();
  return infos;
}

const DatasetInfo* find_dataset(std::string_view name) {
  const Entry* e = find_entry(name);
  return e ? &e->info : nullptr;
}

FloatAnimation generate(std::string_view name, const GenerateOptions& opt) {
  const Entry* entry = find_entry(name);
  if (!entry) {
    std::string known;
    for (const auto& e : kEntries) known += (known.empty() ? "" : ", ") + std::string(e.info.name);
    throw UsageError("unknown data set '" + std::string(name) + "' (known: " + known + ")");
  }
  const Extent3 size = opt.size.value_or(entry->info.default_size);
  const uint32_t steps = opt.steps.value_or(entry->info.default_steps);
  if (size.x == 0 || size.y == 0 || size.z == 0) throw UsageError("the size " + size.to_string() + " is empty");
  if (steps == 0) throw UsageError("a data set needs at least one step");
  if (!checked_product(size.x, size.y, size.z, steps, sizeof(float)))
    throw UsageError("the size " + size.to_string() + " x " + std::to_string(steps) + " steps is too large");

  std::unique_ptr<StepGenerator> gen = entry->make(size, steps, opt.seed);
  FloatAnimation out;
  out.extent = size;
  out.source_type = VoxelType::F32;
  out.steps.resize(steps);
  const std::string what = "generating " + std::string(name);
  const uint64_t total = uint64_t(steps) * size.z;
  std::atomic<uint64_t> done{0};
  const uint64_t slice_voxels = uint64_t(size.x) * size.y;
  // Allocating (and so first touching) 100s of MB is slow: the next step's memory is allocated while the
  // current step is generated.
  tbb::task_group allocate_next;
  auto allocate = [&](uint32_t t) {
    if (t < steps && (entry->info.time_varying || t == 0)) out.steps[t].resize(size.voxels());
  };
  allocate(0);
  for (uint32_t t = 0; t < steps; ++t) {
    auto& step = out.steps[t];
    if (!entry->info.time_varying && t > 0) {  // a static data set repeats its volume
      step = out.steps[0];
      report(opt.progress, what, done += size.z, total);
      continue;
    }
    allocate_next.run([&allocate, t] { allocate(t + 1); });
    gen->begin_step(t);
    tbb::parallel_for(uint32_t(0), size.z, [&](uint32_t z) {
      gen->slice(t, z, step.data() + z * slice_voxels);
      report(opt.progress, what, ++done, total);
    });
    allocate_next.wait();
  }
  return out;
}

}  // namespace pvtc::data
