// What `pvtc render` and pvtc.render() ask for, in their words, with the defaults both show: which renderer,
// the scene, and each renderer's choices. One definition of the words, the defaults and the checks between
// them, so the two front ends draw the same frame from the same words (pbrt's Create(parameters) habit).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "container/container.h"
#include "reference/ideal_renderer.h"
#include "reference/renderer.h"
#include "reference/scene.h"
#include "reference/transfer_function.h"
#include "util/name_table.h"

namespace pvtc::request {

enum class Renderer : uint8_t { Gl, Reference, Ideal };
inline constexpr NameEntry<Renderer> kRendererNames[] = {
    {Renderer::Gl, "gl"}, {Renderer::Reference, "reference"}, {Renderer::Ideal, "ideal"}};
// The texture the GL path samples: GL_TEXTURE_2D_ARRAY (every driver) or NV_texture_compression_vtc's 3D.
enum class Texture : uint8_t { Array, Vtc };
inline constexpr NameEntry<Texture> kTextureNames[] = {{Texture::Array, "array"}, {Texture::Vtc, "vtc"}};

// The scene of a container's step, as pvtc render, pvtc trace and pvtc.render() take it.
struct SceneRequest {
  uint32_t step = 0, slices = 0;  // slices 0: the volume's diagonal
  std::array<double, 3> rotate{0, 0, 0};
  double scale = 1.0;
  uint32_t width = 512, height = 512;
  std::string tf{reference::kDefaultTransferFunction}, layers = "fixed8";
  std::string ccc;  // empty: the file's formula
};

struct RenderRequest {
  SceneRequest scene;
  std::string renderer = "gl";
  int device = -1;              // gl: EGL device index, -1 Mesa's surfaceless platform
  std::string driver = "auto";  // gl: auto, llvmpipe or softpipe; reference: the default model's driver
  std::string texture = "array";
  std::string reference_model;  // reference: empty for the driver's
  bool without_defects = false;
  std::string slice_range = "analytic", pixel_loop = "best";
  std::string ideal = "slices";
  double march_step = 0.25;
};

// The request's words as the libraries' values, checked against each other.
struct RenderChoice {
  Renderer renderer = Renderer::Gl;
  Texture texture = Texture::Array;
  reference::SliceRangeMethod range = reference::SliceRangeMethod::Analytic;
  reference::PixelLoop loop = reference::PixelLoop::Best;
  reference::IdealIntegration ideal = reference::IdealIntegration::Slices;
};

// FieldError (util/error.h) for a word not in its table or options that do not go together.
RenderChoice choose(const RenderRequest& r);

// "WIDTHxHEIGHT" → (width, height); FieldError naming `field` otherwise.
std::pair<uint32_t, uint32_t> parse_size(const std::string& s, std::string_view field = "size");

// The scene parameters of `s` for the container with header `h` read from `input` (FieldError for a step it
// lacks or a bad word); the region is the whole view.
reference::SceneParams scene_params(const SceneRequest& s, const ContainerHeader& h, const std::string& input);
// The scene itself, its transfer function resolved.
reference::Scene make_scene(const reference::SceneParams& p, const SceneRequest& s, const ContainerHeader& h);

// The driver model the reference follows: `name` if given (UsageError for an unknown one), else the one of
// the software driver `driver` names (llvmpipe for auto; UnsupportedError for a driver that is none).
const reference::DriverModel& reference_model(const std::string& name, const std::string& driver);
// The reference renderer's options for `scene`: the model (without its defects where asked), checked to draw
// a frame of that size, the slice range and the pixel loop.
reference::RenderOptions reference_options(const RenderRequest& r, const RenderChoice& c,
                                           const reference::Scene& scene);
reference::IdealOptions ideal_options(const RenderRequest& r, const RenderChoice& c);

}  // namespace pvtc::request
