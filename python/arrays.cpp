#include "python/arrays.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "util/error.h"

namespace pvtc::python {
namespace {

// A numpy array in the host's byte order (a byte-swapped one is converted: its one copy).
py::array native_order(const py::array& a) {
  if (a.dtype().attr("isnative").cast<bool>()) return a;
  return a.attr("astype")(a.dtype().attr("newbyteorder")("="));
}

std::string dtype_name(const py::array& a) { return py::str(a.dtype()); }

// The shape and byte strides of a (T, Z, Y, X) or (Z, Y, X) array.
struct VolumeShape {
  uint32_t t = 1;
  Extent3 extent;
  py::ssize_t stride[4] = {0, 0, 0, 0};  // bytes, t z y x
};

VolumeShape volume_shape(const py::array& a) {
  if (a.ndim() != 3 && a.ndim() != 4)
    throw UsageError("a volume array is (T, Z, Y, X) or (Z, Y, X); this one has " + std::to_string(a.ndim()) +
                     " dimensions");
  VolumeShape s;
  const int first = a.ndim() == 4 ? 1 : 0;
  auto dim = [&](int i) {
    if (a.shape(i) <= 0 || uint64_t(a.shape(i)) > std::numeric_limits<uint32_t>::max())
      throw UsageError("a volume array needs every dimension in 1..2^32-1; its shape has " +
                       std::to_string(a.shape(i)));
    return uint32_t(a.shape(i));
  };
  if (first) s.t = dim(0), s.stride[0] = a.strides(0);
  s.extent = {dim(first + 2), dim(first + 1), dim(first)};
  s.stride[1] = a.strides(first);
  s.stride[2] = a.strides(first + 1);
  s.stride[3] = a.strides(first + 2);
  return s;
}

// Every sample of the array, converted by `put(step, index, sample)`, read in place whatever the strides.
template <class T, class Put>
void gather(const py::array& a, const VolumeShape& s, Put put) {
  const char* base = static_cast<const char*>(a.data());
  const Extent3& e = s.extent;
  for (uint32_t t = 0; t < s.t; ++t)
    for (uint32_t z = 0; z < e.z; ++z)
      for (uint32_t y = 0; y < e.y; ++y) {
        const char* row =
            base + py::ssize_t(t) * s.stride[0] + py::ssize_t(z) * s.stride[1] + py::ssize_t(y) * s.stride[2];
        const uint64_t at = e.index(0, y, z);
        for (uint32_t x = 0; x < e.x; ++x) {
          T v;
          std::memcpy(&v, row + py::ssize_t(x) * s.stride[3], sizeof v);
          put(t, at + x, v);
        }
      }
}

template <class F>
void dispatch(const py::array& a, char kind, py::ssize_t size, F f) {
  if (kind == 'u' && size == 1) return f(uint8_t{}, VoxelType::U8);
  if (kind == 'i' && size == 2) return f(int16_t{}, VoxelType::I16);
  if (kind == 'u' && size == 2) return f(uint16_t{}, VoxelType::U16);
  if (kind == 'f' && size == 4) return f(float{}, VoxelType::F32);
  if (kind == 'f' && size == 8) return f(double{}, VoxelType::F64);
  throw UsageError("volume arrays are uint8, int16, uint16, float32 or float64 (as pvtc encode reads), not " +
                   dtype_name(a));
}

}  // namespace

py::array as_array(const py::object& o, const char* what) {
  py::array a = py::array::ensure(o);
  if (!a)
    throw py::type_error(std::string(what) + " must be a numpy array (or convertible to one) or a path, not " +
                         std::string(py::str(o.get_type().attr("__name__"))));
  return a;
}

FloatAnimation float_animation_from_array(const py::array& in, const Spacing3& spacing) {
  const py::array a = native_order(in);
  const VolumeShape s = volume_shape(a);
  FloatAnimation f;
  f.extent = s.extent;
  f.spacing = spacing;
  f.steps.assign(s.t, std::vector<float>(s.extent.voxels()));
  dispatch(a, a.dtype().kind(), a.itemsize(), [&](auto sample, VoxelType type) {
    using T = decltype(sample);
    f.source_type = type;
    gather<T>(a, s, [&](uint32_t t, uint64_t i, T v) { f.steps[t][i] = float(v); });
  });
  return f;
}

Animation animation_from_array(const py::array& in, const Spacing3& spacing) {
  const py::array a = native_order(in);
  if (a.dtype().kind() == 'u' && a.itemsize() == 1) {
    // 8-bit input is kept as it is (SPEC §1 normalises wider input only), as io::load_animation keeps it.
    const VolumeShape s = volume_shape(a);
    Animation out;
    out.extent = s.extent;
    out.spacing = spacing;
    out.range = ValueRange{0, 255, VoxelType::U8};
    out.steps.assign(s.t, std::vector<uint8_t>(s.extent.voxels()));
    gather<uint8_t>(a, s, [&](uint32_t t, uint64_t i, uint8_t v) { out.steps[t][i] = v; });
    return out;
  }
  const FloatAnimation f = float_animation_from_array(a, spacing);
  for (const auto& step : f.steps)
    for (float v : step)
      if (!std::isfinite(v)) throw UsageError("the array holds a NaN or infinite value, which cannot be normalised");
  return quantize(f);
}

compare::Image image_from_array(const py::array& in) {
  py::array a = native_order(in);
  if (a.ndim() != 2 && a.ndim() != 3)
    throw UsageError("an image array is (H, W) or (H, W, C); this one has " + std::to_string(a.ndim()) + " dimensions");
  const py::ssize_t h = a.shape(0), w = a.shape(1), c = a.ndim() == 3 ? a.shape(2) : 1;
  if (c < 1 || c > 4) throw UsageError("an image array has 1 to 4 channels, not " + std::to_string(c));
  if (h > std::numeric_limits<int>::max() || w > std::numeric_limits<int>::max())
    throw UsageError("an image array of " + std::to_string(w) + " x " + std::to_string(h) + " pixels is too large");
  const char kind = a.dtype().kind();
  compare::SampleType type;
  if (kind == 'u' && a.itemsize() == 1)
    type = compare::SampleType::u8;
  else if (kind == 'u' && a.itemsize() == 2)
    type = compare::SampleType::u16;
  else if (kind == 'f' && a.itemsize() == 2)
    type = compare::SampleType::f16;
  else if (kind == 'f' && (a.itemsize() == 4 || a.itemsize() == 8))
    type = compare::SampleType::f32;
  else
    throw UsageError("image arrays are uint8, uint16, float16, float32 or float64, not " + dtype_name(a));
  // Half floats have no C++ type here: numpy widens them (exactly) to float32, the one copy.
  if (type == compare::SampleType::f16) a = a.attr("astype")("float32");
  compare::Image img(int(w), int(h), int(c), type);
  const char* base = static_cast<const char*>(a.data());
  const py::ssize_t sy = a.strides(0), sx = a.strides(1), sc = a.ndim() == 3 ? a.strides(2) : 0;
  auto copy = [&](auto sample) {
    using T = decltype(sample);
    for (py::ssize_t y = 0; y < h; ++y)
      for (py::ssize_t x = 0; x < w; ++x)
        for (py::ssize_t k = 0; k < c; ++k) {
          T v;
          std::memcpy(&v, base + y * sy + x * sx + k * sc, sizeof v);
          img.at(int(x), int(y), int(k)) = float(v);
        }
  };
  if (type == compare::SampleType::u8)
    copy(uint8_t{});
  else if (type == compare::SampleType::u16)
    copy(uint16_t{});
  else if (a.itemsize() == 4)
    copy(float{});
  else
    copy(double{});
  return img;
}

py::array_t<uint8_t> to_numpy(std::vector<uint8_t>&& bytes, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<uint8_t>(std::move(bytes));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<uint8_t>*>(p); });
  return py::array_t<uint8_t>(shape, owned->data(), owner);
}

}  // namespace pvtc::python
