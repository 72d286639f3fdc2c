// OpenVDB input through libopenvdb: one file, or a numbered sequence of files, one step each. The grid
// named LoadOptions::grid is made dense over the union of its active bounding boxes in every step (one
// extent for the whole animation; the background value elsewhere). Scalar float, double and int32 grids
// are read as they are, vec3 grids by LoadOptions::component. Spacing is the grid's voxel size.
// OpenVDB's headers are heavy: this is the one translation unit that includes them.
#include <openvdb/openvdb.h>

#include <mutex>
#include <string>

#include "io/readers.h"
#include "util/checked.h"
#include "util/error.h"
#include "util/isolated.h"

namespace pvtc::io {

namespace {

void init() {
  static std::once_flag once;
  std::call_once(once, [] { openvdb::initialize(); });
}

struct GridFile {
  openvdb::GridBase::Ptr grid;
  openvdb::CoordBBox active;  // empty when the grid has no active voxel
};

// OpenVDB's message, at most 600 characters: it may quote a string read from the file (a damaged grid
// type of megabytes was found by the long fuzz run, docs/fuzzing.md).
std::string library_message(const std::exception& e) {
  std::string s = e.what();
  return s.size() > 600 ? s.substr(0, 600) + " ... (" + std::to_string(s.size()) + " characters)" : s;
}

std::string grid_list(const openvdb::GridPtrVec& grids) {
  std::string s;
  for (const auto& g : grids) s += (s.empty() ? "" : ", ") + g->getName() + " (" + g->valueType() + ")";
  return s.empty() ? "no grids" : s;
}

openvdb::io::File open_file(const std::filesystem::path& path) {
  openvdb::io::File file(path.string());
  file.open(false);  // everything read now: no memory-mapped delayed loading of a file that may change
  return file;
}

// Reads the grid `name` of one file, with its active bounding box.
GridFile read_grid(const std::filesystem::path& path, const std::string& name) {
  openvdb::io::File file = open_file(path);
  if (!file.hasGrid(name)) {
    const std::string have = grid_list(*file.readAllGridMetadata());
    throw UsageError(path.string() + ": has no grid '" + name + "'; choose one with --grid (it holds: " + have + ")");
  }
  GridFile out;
  out.grid = file.readGrid(name);
  file.close();
  out.active = out.grid->evalActiveVoxelBoundingBox();
  return out;
}

// The grid's values over `box` into `out` (x fastest), as float, through `pick` (a component of vectors).
template <typename GridT, typename Pick>
void densify(const GridT& grid, const openvdb::CoordBBox& box, float* out, Pick pick) {
  auto acc = grid.getConstAccessor();
  const openvdb::Coord lo = box.min(), hi = box.max();
  size_t i = 0;
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) out[i++] = pick(acc.getValue(openvdb::Coord(x, y, z)));
}

// One step: returns false if the grid's type is not one that is read.
bool densify_any(const openvdb::GridBase& base, const openvdb::CoordBBox& box, float* out, int component) {
  if (auto* g = dynamic_cast<const openvdb::FloatGrid*>(&base)) {
    densify(*g, box, out, [](float v) { return v; });
  } else if (auto* g = dynamic_cast<const openvdb::DoubleGrid*>(&base)) {
    densify(*g, box, out, [](double v) { return float(v); });
  } else if (auto* g = dynamic_cast<const openvdb::Int32Grid*>(&base)) {
    densify(*g, box, out, [](int32_t v) { return float(v); });
  } else if (auto* g = dynamic_cast<const openvdb::Vec3SGrid*>(&base)) {
    densify(*g, box, out, [component](const openvdb::Vec3s& v) { return v[component]; });
  } else if (auto* g = dynamic_cast<const openvdb::Vec3DGrid*>(&base)) {
    densify(*g, box, out, [component](const openvdb::Vec3d& v) { return float(v[component]); });
  } else {
    return false;
  }
  return true;
}

}  // namespace

Loaded read_vdb(const std::vector<std::filesystem::path>& files, const LoadOptions& opt) {
  init();
  check_step_count(files.front(), files.size());
  Loaded out;
  FloatAnimation& a = out.data;
  std::vector<GridFile> grids;
  openvdb::CoordBBox all;
  // Every file's grid first (sparse, so small): the union of their active boxes is the extent.
  for (const auto& path : files) {
    try {
      grids.push_back(read_grid(path, opt.grid));
    } catch (const UsageError&) {
      throw;
    } catch (const std::exception& e) {
      throw FileError(path, "not a readable OpenVDB file (" + library_message(e) + ")");
    }
    const auto& g = *grids.back().grid;
    const bool vector = g.valueType().rfind("vec3", 0) == 0;
    if (vector && !opt.component)
      throw UsageError(path.string() + ": grid '" + opt.grid + "' holds vectors (" + g.valueType() +
                       "); choose one component with --component 0, 1 or 2");
    if (!vector && opt.component)
      throw UsageError(path.string() + ": grid '" + opt.grid + "' is scalar (" + g.valueType() +
                       "); --component is for vector grids");
    if (!grids.back().active.empty()) all.expand(grids.back().active);
    const openvdb::Vec3d vs = g.voxelSize();
    const Spacing3 sp{vs[0], vs[1], vs[2]};
    if (grids.size() == 1)
      a.spacing = sp;
    else if (!(sp == a.spacing))
      throw FileError(path, "the voxel size of grid '" + opt.grid + "' differs from the sequence's first file");
    report(opt.progress, "reading grids", grids.size(), files.size());
  }
  if (all.empty()) throw FileError(files.front(), "grid '" + opt.grid + "' has no active voxels in any step");
  if (!(a.spacing.x > 0 && a.spacing.y > 0 && a.spacing.z > 0)) a.spacing = {1, 1, 1};
  const openvdb::Coord dim = all.dim();
  a.extent = {uint32_t(dim.x()), uint32_t(dim.y()), uint32_t(dim.z())};
  // A sparse file's bounding box says nothing about its size in bytes: the dense copy is held to a limit.
  const auto dense = checked_product(a.extent.x, a.extent.y, a.extent.z, files.size());
  if (!dense || *dense > opt.max_dense_voxels)
    throw FileError(files.front(), "grid '" + opt.grid + "' made dense over the active voxels' bounding box " + "[" +
                                       std::to_string(all.min().x()) + "," + std::to_string(all.min().y()) + "," +
                                       std::to_string(all.min().z()) + "]..[" + std::to_string(all.max().x()) + "," +
                                       std::to_string(all.max().y()) + "," + std::to_string(all.max().z()) + "] is " +
                                       a.extent.to_string() + " x " + std::to_string(files.size()) +
                                       " step(s), more than the " + std::to_string(opt.max_dense_voxels) +
                                       " voxels that are read");
  expect_memory(*dense * sizeof(float));  // validated: the dense copy (util/isolated.h)
  a.source_type = grids.front().grid->valueType() == "double" || grids.front().grid->valueType() == "vec3d"
                      ? VoxelType::F64
                      : VoxelType::F32;
  a.steps.resize(files.size());
  for (size_t t = 0; t < files.size(); ++t) {
    a.steps[t].resize(a.extent.voxels());
    if (!densify_any(*grids[t].grid, all, a.steps[t].data(), opt.component.value_or(0)))
      throw FileError(files[t], "grid '" + opt.grid + "' is of type " + grids[t].grid->valueType() +
                                    "; float, double, int32, vec3s and vec3d grids are read");
    grids[t].grid.reset();
    report(opt.progress, "reading", t + 1, files.size());
  }
  return out;
}

std::vector<std::string> list_vdb(const std::filesystem::path& path) {
  init();
  std::vector<std::string> lines{"OpenVDB grids (name, value type, active voxels, active bounding box):"};
  try {
    openvdb::io::File file = open_file(path);
    const openvdb::GridPtrVecPtr grids = file.readAllGridMetadata();  // kept: the loop must not outlive it
    for (const auto& g : *grids) {
      std::string line = g->getName() + "  " + g->valueType();
      auto count = g->getMetadata<openvdb::Int64Metadata>(openvdb::GridBase::META_FILE_VOXEL_COUNT);
      if (count) line += "  " + std::to_string(count->value()) + " active";
      auto lo = g->getMetadata<openvdb::Vec3IMetadata>(openvdb::GridBase::META_FILE_BBOX_MIN);
      auto hi = g->getMetadata<openvdb::Vec3IMetadata>(openvdb::GridBase::META_FILE_BBOX_MAX);
      if (lo && hi) line += "  " + lo->value().str() + " .. " + hi->value().str();
      lines.push_back(line);
    }
    file.close();
  } catch (const std::exception& e) {
    throw FileError(path, "not a readable OpenVDB file (" + library_message(e) + ")");
  }
  return lines;
}

}  // namespace pvtc::io
