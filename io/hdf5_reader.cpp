// HDF5 input through libhdf5: every dataset of the file, by path ("/fields/density"), described as an
// ArrayVar (io/array_source.h). Dimension names come from attached dimension scales (HDF5's high-level
// H5DS API, which netCDF-4 and h5py write), else dim0, dim1, ...; a dimension whose maximum size is
// H5S_UNLIMITED is unlimited. The CF attributes are read when present, as for NetCDF. The library's own
// error printing is off; its error stack goes into the FileError instead.
#include <hdf5.h>
#include <hdf5_hl.h>

#include <algorithm>
#include <cstring>
#include <system_error>
#include <utility>

#include "io/array_source.h"
#include "util/error.h"

namespace pvtc::io {

namespace {

struct Hid {
  hid_t id = H5I_INVALID_HID;
  herr_t (*close)(hid_t) = nullptr;
  Hid() = default;
  Hid(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  Hid(Hid&& o) noexcept : id(o.id), close(o.close) { o.id = H5I_INVALID_HID; }
  Hid& operator=(Hid&& o) noexcept {
    std::swap(id, o.id);
    std::swap(close, o.close);
    return *this;
  }
  ~Hid() {
    if (id >= 0 && close) close(id);
  }
  explicit operator bool() const { return id >= 0; }
};

// The innermost messages of HDF5's error stack: what went wrong, in the library's words.
std::string hdf5_error() {
  std::string s;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* data) -> herr_t {
        auto* out = static_cast<std::string*>(data);
        if (n < 2 && e && e->desc && *e->desc) *out += (out->empty() ? "" : "; ") + std::string(e->desc);
        return 0;
      },
      &s);
  H5Eclear2(H5E_DEFAULT);
  return s.empty() ? "" : " (HDF5: " + s + ")";
}

void quiet() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

std::string string_attribute(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return {};
  Hid attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (!attr) return {};
  Hid type(H5Aget_type(attr.id), H5Tclose);
  if (!type || H5Tget_class(type.id) != H5T_STRING) return {};
  Hid space(H5Aget_space(attr.id), H5Sclose);
  if (!space || H5Sget_simple_extent_npoints(space.id) != 1) return {};
  if (H5Tis_variable_str(type.id) > 0) {
    Hid mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mem.id, H5T_VARIABLE);
    char* p = nullptr;
    if (H5Aread(attr.id, mem.id, &p) < 0 || !p) return {};
    std::string s(p, strnlen(p, 4096));
    H5free_memory(p);
    return s;
  }
  const size_t size = H5Tget_size(type.id);
  if (size == 0 || size > 4096) return {};
  Hid mem(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mem.id, size);
  std::string s(size, '\0');
  if (H5Aread(attr.id, mem.id, s.data()) < 0) return {};
  s.resize(strnlen(s.c_str(), size));
  return s;
}

std::vector<double> number_attribute(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return {};
  Hid attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (!attr) return {};
  Hid type(H5Aget_type(attr.id), H5Tclose);
  const H5T_class_t c = type ? H5Tget_class(type.id) : H5T_NO_CLASS;
  if (c != H5T_INTEGER && c != H5T_FLOAT) return {};
  Hid space(H5Aget_space(attr.id), H5Sclose);
  const hssize_t n = space ? H5Sget_simple_extent_npoints(space.id) : 0;
  if (n <= 0 || n > 1024) return {};
  std::vector<double> v(static_cast<size_t>(n));
  if (H5Aread(attr.id, H5T_NATIVE_DOUBLE, v.data()) < 0) return {};
  return v;
}

std::string type_name(hid_t type, bool* numeric, uint64_t* bytes) {
  const H5T_class_t c = H5Tget_class(type);
  const size_t size = H5Tget_size(type);
  *bytes = size;
  *numeric = false;
  if (c == H5T_FLOAT && (size == 4 || size == 8)) {
    *numeric = true;
    return size == 4 ? "float32" : "float64";
  }
  if (c == H5T_INTEGER && (size == 1 || size == 2 || size == 4 || size == 8)) {
    *numeric = true;
    return std::string(H5Tget_sign(type) == H5T_SGN_NONE ? "uint" : "int") + std::to_string(size * 8);
  }
  switch (c) {
    case H5T_STRING:
      return "string";
    case H5T_COMPOUND:
      return "compound";
    case H5T_ENUM:
      return "enum";
    case H5T_ARRAY:
      return "array";
    case H5T_REFERENCE:
      return "reference";
    default:
      return "type class " + std::to_string(int(c));
  }
}

std::string last_component(const std::string& p) {
  const size_t slash = p.rfind('/');
  return slash == std::string::npos ? p : p.substr(slash + 1);
}

class Hdf5Source final : public ArraySource {
 public:
  explicit Hdf5Source(const std::filesystem::path& path) : path_(path) {
    quiet();
    file_ = Hid(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    if (!file_) throw FileError(path, "not a readable HDF5 file" + hdf5_error());
    std::error_code ec;
    file_bytes_ = std::filesystem::file_size(path, ec);
    if (H5Lvisit(file_.id, H5_INDEX_NAME, H5_ITER_INC, &Hdf5Source::visit, this) < 0)
      throw FileError(path, "listing its datasets failed" + hdf5_error());
  }

  const std::vector<ArrayVar>& variables() const override { return vars_; }
  std::string library() const override { return "HDF5"; }
  // Chunks may be deflate-compressed (other filters are not counted on).
  uint64_t max_data_bytes() const override { return file_bytes_ * kMaxDeflateRatio; }

  void read(const ArrayVar& var, const std::vector<uint64_t>& start, const std::vector<uint64_t>& count,
            double* out) const override {
    Hid ds(H5Dopen2(file_.id, var.name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!ds) throw FileError(path_, "opening " + var.name + " failed" + hdf5_error());
    std::vector<hsize_t> s(start.begin(), start.end()), c(count.begin(), count.end());
    Hid file_space(H5Dget_space(ds.id), H5Sclose);
    Hid mem_space(H5Screate_simple(int(c.size()), c.data(), nullptr), H5Sclose);
    if (!file_space || !mem_space ||
        H5Sselect_hyperslab(file_space.id, H5S_SELECT_SET, s.data(), nullptr, c.data(), nullptr) < 0 ||
        H5Dread(ds.id, H5T_NATIVE_DOUBLE, mem_space.id, file_space.id, H5P_DEFAULT, out) < 0)
      throw FileError(path_, "reading " + var.name + " failed" + hdf5_error());
  }

 private:
  static herr_t visit(hid_t group, const char* name, const H5L_info_t* info, void* self_ptr) {
    auto* self = static_cast<Hdf5Source*>(self_ptr);
    if (info->type != H5L_TYPE_HARD || self->vars_.size() >= 100000) return 0;
    Hid obj(H5Oopen(group, name, H5P_DEFAULT), H5Oclose);
    if (!obj || H5Iget_type(obj.id) != H5I_DATASET) {
      H5Eclear2(H5E_DEFAULT);
      return 0;
    }
    self->describe(obj.id, "/" + std::string(name));
    return 0;
  }

  void describe(hid_t ds, const std::string& name) {
    ArrayVar v;
    v.name = name;
    Hid type(H5Dget_type(ds), H5Tclose);
    Hid space(H5Dget_space(ds), H5Sclose);
    if (!type || !space) return;
    v.type = type_name(type.id, &v.numeric, &v.element_bytes);
    const int rank = H5Sget_simple_extent_ndims(space.id);
    if (rank < 0 || rank > H5S_MAX_RANK) return;
    std::vector<hsize_t> dims(static_cast<size_t>(rank)), maxdims(static_cast<size_t>(rank));
    H5Sget_simple_extent_dims(space.id, dims.data(), maxdims.data());
    for (int d = 0; d < rank; ++d) {
      ArrayDim dim{"dim" + std::to_string(d), dims[d], maxdims[d] == H5S_UNLIMITED, false};
      // The first scale attached to this dimension names it (netCDF-4 and h5py attach one).
      std::string scale;
      if (H5DSget_num_scales(ds, unsigned(d)) > 0) {
        H5DSiterate_scales(
            ds, unsigned(d), nullptr,
            [](hid_t, unsigned, hid_t dsid, void* data) -> herr_t {
              char buf[1024] = {};
              if (H5Iget_name(dsid, buf, sizeof buf) > 0) *static_cast<std::string*>(data) = buf;
              return 1;  // the first is enough
            },
            &scale);
        if (!scale.empty()) {
          dim.name = last_component(scale);
          Hid sd(H5Dopen2(file_.id, scale.c_str(), H5P_DEFAULT), H5Dclose);
          if (sd)
            dim.cf_time = string_attribute(sd.id, "axis") == "T" ||
                          string_attribute(sd.id, "standard_name") == "time" ||
                          string_attribute(sd.id, "units").find(" since ") != std::string::npos;
        }
      }
      H5Eclear2(H5E_DEFAULT);
      dim.cf_time = dim.cf_time || dim.name == "time";
      v.dims.push_back(dim);
    }
    v.coordinate = string_attribute(ds, "CLASS") == "DIMENSION_SCALE";
    if (auto a = number_attribute(ds, "scale_factor"); !a.empty()) v.scale_factor = a[0];
    if (auto a = number_attribute(ds, "add_offset"); !a.empty()) v.add_offset = a[0];
    v.fill_values = number_attribute(ds, "_FillValue");
    for (double m : number_attribute(ds, "missing_value")) v.fill_values.push_back(m);
    if (auto r = number_attribute(ds, "valid_range"); r.size() == 2) v.valid_min = r[0], v.valid_max = r[1];
    if (auto r = number_attribute(ds, "valid_min"); !r.empty()) v.valid_min = r[0];
    if (auto r = number_attribute(ds, "valid_max"); !r.empty()) v.valid_max = r[0];
    v.actual_range = number_attribute(ds, "actual_range");
    H5Eclear2(H5E_DEFAULT);
    vars_.push_back(std::move(v));
  }

  std::filesystem::path path_;
  Hid file_;
  uint64_t file_bytes_ = 0;
  std::vector<ArrayVar> vars_;
};

}  // namespace

std::unique_ptr<ArraySource> open_hdf5(const std::filesystem::path& path) { return std::make_unique<Hdf5Source>(path); }

// netCDF-4 files are HDF5 files whose root group carries _NCProperties (netCDF 4.4.1 and later).
bool is_netcdf4(const std::filesystem::path& path) {
  quiet();
  Hid file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file) {
    H5Eclear2(H5E_DEFAULT);
    return false;
  }
  const bool yes = H5Aexists(file.id, "_NCProperties") > 0;
  H5Eclear2(H5E_DEFAULT);
  return yes;
}

}  // namespace pvtc::io
