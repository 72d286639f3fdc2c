// numpy arrays in and out. In: any array through the buffer protocol, its samples read once in place
// (strided arrays too, without a first contiguous copy) into the libraries' data model. Out: a buffer the
// library made is handed to numpy as it is, kept alive by the array (no copy).
#pragma once

#include <cstdint>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "codec/volume.h"
#include "compare/image.h"

namespace pvtc::python {

namespace py = pybind11;

// `o` as a numpy array (a list or anything numpy converts), TypeError naming `what` otherwise.
py::array as_array(const py::object& o, const char* what);

// (T, Z, Y, X) or (Z, Y, X) voxels as an animation, normalised as `pvtc encode` normalises a file of that
// type (SPEC §1): uint8 kept as codes (range 0..255), int16, uint16, float32 and float64 mapped linearly
// from the animation's min and max. ValueError for another dtype or shape, a NaN or an infinity.
Animation animation_from_array(const py::array& a, const Spacing3& spacing);
// The same as float, unnormalised (the ideal renderer's ground truth).
FloatAnimation float_animation_from_array(const py::array& a, const Spacing3& spacing);

// (H, W), (H, W, C) with C in 1..4, row 0 at the top: uint8, uint16, float16 or float32/64, as compare/
// holds images read from a file of that sample type.
compare::Image image_from_array(const py::array& a);

// `bytes` as an array of `shape`, owning them: no copy.
py::array_t<uint8_t> to_numpy(std::vector<uint8_t>&& bytes, std::vector<py::ssize_t> shape);

}  // namespace pvtc::python
