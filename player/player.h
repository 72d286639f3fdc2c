// The out-of-core player (SPEC §5, §6, §10). Frame f renders step f mod T of a container file with the
// view turning 2° about X and Y per frame; a group is read (checksum verified), LZO-decompressed,
// uploaded and only when the step moves into another group.
//
//   threaded: `loaders` threads read and decompress groups ahead into a StagingRing of `ring_slots`
//             decoded groups (memory bounded whatever T is); the calling thread, which must have the GL
//             context current, uploads each through GroupTexture's two PBOs and renders.
//   serial:   the calling thread does read, decompress, upload and render one after another.
//
// GPU stages are bounded with glFinish. A group that cannot be read or decoded (damaged, truncated, even
// while playing) stops the play: play() throws FileError naming the file, the step, the group and its
// steps, and the problem; nothing is rendered from a bad group. With OnError::Skip its frames are skipped
// instead. Either way the loader threads are joined and the staging buffers freed before play() returns.
// Thread safety: one play() per GL context at a time.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>

#include "container/container.h"
#include "gpu/context.h"
#include "gpu/slice_renderer.h"
#include "gpu/volume_texture.h"
#include "player/play_stats.h"
#include "reference/scene.h"
#include "reference/transfer_function.h"
#include "util/progress.h"

namespace pvtc::player {

enum class Pipeline : uint8_t { Serial = 0, Threaded = 1 };
enum class CacheMode : uint8_t { Warm = 0, Cold = 1 };
// What a group that cannot be played does: stop the play (FileError), or skip its frames and go on.
enum class OnError : uint8_t { Stop = 0, Skip = 1 };

// One frame of an interactive play (the window), chosen by PlayOptions::next_frame.
struct FrameRequest {
  uint64_t position = 0;                            // the schedule's frame: step position mod T
  std::array<double, 3> rotation_deg{};             // the view
  const reference::TransferFunction* tf = nullptr;  // non-null: render with this one from now on
};

struct PlayOptions {
  uint64_t frames = 0;  // 0: T, the whole animation once
  bool loop = false;    // play until *stop becomes true (frames ignored)
  const std::atomic<bool>* stop = nullptr;
  uint32_t width = 256, height = 256;
  uint32_t slices = 0;             // 0: the volume's diagonal
  reference::TransferFunction tf;  // empty points: the default preset (reference::kDefaultTransferFunction)
  Pipeline pipeline = Pipeline::Threaded;
  CacheMode cache = CacheMode::Warm;
  IoMode io = IoMode::Cached;  // Direct: groups read with O_DIRECT, every read cold (container.h)
  uint32_t loaders = 2;        // threaded: loader threads
  uint32_t ring_slots = 4;     // threaded: decoded groups staged at most
  bool render = true;          // false: the data path alone (load + upload)
  double deg_per_frame = 2.0;
  bool keep_per_frame = true;  // record every frame's timings (a long --loop may turn it off)
  // Called on the GL thread right after a group is uploaded (before rendering from it), and after each
  // frame is rendered (before the next starts); tests read the texture and the image back there.
  std::function<void(uint32_t group, const gpu::GroupTexture&)> on_upload;
  std::function<void(const FrameTiming&, const gpu::SliceRenderer*)> on_frame;
  Progress progress;  // "playing", frames done of frames
  // Skip: each group load that failed is reported here (file, group, its steps, the problem) and the
  // frames needing it are not rendered; the play fails anyway once every group of a pass has failed.
  OnError on_error = OnError::Stop;
  std::function<void(const std::string& message)> on_skip;
  // Interactive play: asked before every frame what to show (false ends the play); frames, loop and stop
  // are then ignored. Stepping backwards restarts the loaders at the load that position needs.
  std::function<bool(FrameRequest&)> next_frame;
};

PlayStats play(gpu::GlContext& ctx, const std::filesystem::path& file, const PlayOptions& options);

}  // namespace pvtc::player
