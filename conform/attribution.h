// Where in the pipeline a frame first differs (docs/conformance.md, "Stage attribution"): the evidence of
// one differing frame — the driver's copy of the frame's blocks, and the slice shader's intermediate
// values at the worst pixel (reference::SliceReadout) — set against what the reference computes at the same
// point, stage by stage in reference::Stage order. The driver's own stages (filter, blend, ...) are
// judged by the probes (runner.cpp); this judges the frame's data and the shader.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "codec/format.h"
#include "compare/image.h"
#include "conform/block_inspect.h"
#include "reference/driver_model.h"
#include "reference/renderer.h"
#include "reference/scene.h"
#include "reference/slice_readout.h"
#include "reference/stage.h"

namespace pvtc::conform {

struct Finding {
  reference::Stage stage = reference::Stage::None;
  std::string detail;
  std::optional<BlockRef> block;
};

// The frame's upload: the bytes the driver holds (`held`) against the group payload it was given. For
// PVTC / E-PVTC the first differing block (in block order) and how many differ; raw: the first voxel.
// nullopt when they are equal.
std::optional<Finding> check_upload(Format format, Extent3 extent, uint32_t group, std::span<const uint8_t> payload,
                                    std::span<const uint8_t> held);

// The slice readouts of pixel (px, py) (row 0 at the bottom) against the reference's values for the same
// fragments, back to front: the first slice and value that differ, or nullopt when every one matches.
// Values after the texture unit's filter (filtered, layer interpolation, CCC, transfer) are compared under a
// fixed8 filter model (the reference's trace models that); under float32 (softpipe) the transfer-function
// coordinate only; the shader's own arithmetic before it (coordinates, inside test, layer selection) under
// every model.
std::optional<Finding> check_readout(const reference::Scene& scene, const reference::FrameVolume& volume,
                                     const reference::DriverModel& model, Format format,
                                     const std::vector<reference::SliceReadout>& readout, uint32_t px, uint32_t py);

}  // namespace pvtc::conform
