// The image model of compare/: an RGBA-style image of 1 to 4 channels whose samples are floats holding the
// *code values* of a recorded sample type (0..255 for 8-bit, 0..65535 for 16-bit, nominal 0..1 for half and
// float). Integer code values are exact in a float, so 8- and 16-bit images compare without rounding.
// Code reads pixels through light views (ConstImageView, ImageView: pointer, size, row stride) in the
// manner of dEQP's ConstPixelBufferAccess, so a region of an image is as cheap to pass as the whole.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace pvtc::compare {

// What one sample held in the file it came from (or will be written as).
enum class SampleType : uint8_t { u8, u16, f16, f32 };

std::string_view sample_type_name(SampleType t);  // "uint8", "uint16", "half", "float"
// The code value of full intensity: 255, 65535, or 1 for half and float.
double full_scale(SampleType t);
// Factor from code values to the metrics' unit, 1/255 of full scale (an 8-bit LSB): 255 / full_scale(t).
double to_lsb(SampleType t);

// The name of channel c for an image of n channels: Y; Y A; R G B; R G B A.
std::string_view channel_name(int channels, int c);

struct ConstImageView {
  const float* data = nullptr;
  int width = 0;
  int height = 0;
  int channels = 0;
  ptrdiff_t row_stride = 0;  // in floats
  SampleType type = SampleType::u8;

  const float* pixel(int x, int y) const { return data + ptrdiff_t(y) * row_stride + ptrdiff_t(x) * channels; }
  float at(int x, int y, int c) const { return pixel(x, y)[c]; }
  // The w x h rectangle at (x, y); the caller keeps it inside the image.
  ConstImageView region(int x, int y, int w, int h) const { return {pixel(x, y), w, h, channels, row_stride, type}; }
  bool same_size(const ConstImageView& o) const {
    return width == o.width && height == o.height && channels == o.channels;
  }
};

struct ImageView {
  float* data = nullptr;
  int width = 0;
  int height = 0;
  int channels = 0;
  ptrdiff_t row_stride = 0;
  SampleType type = SampleType::u8;

  float* pixel(int x, int y) const { return data + ptrdiff_t(y) * row_stride + ptrdiff_t(x) * channels; }
  float& at(int x, int y, int c) const { return pixel(x, y)[c]; }
  operator ConstImageView() const { return {data, width, height, channels, row_stride, type}; }
};

// Owns tightly packed samples (row stride = width * channels), zero-initialised.
class Image {
 public:
  Image() = default;
  // Throws std::invalid_argument for channels outside 1..4 or negative sizes.
  Image(int width, int height, int channels, SampleType type);

  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channels_; }
  SampleType type() const { return type_; }
  bool empty() const { return samples_.empty(); }

  float& at(int x, int y, int c) { return samples_[index(x, y, c)]; }
  float at(int x, int y, int c) const { return samples_[index(x, y, c)]; }
  std::span<float> samples() { return samples_; }
  std::span<const float> samples() const { return samples_; }

  ConstImageView view() const { return {samples_.data(), width_, height_, channels_, row_stride(), type_}; }
  ImageView view() { return {samples_.data(), width_, height_, channels_, row_stride(), type_}; }
  operator ConstImageView() const { return view(); }

 private:
  ptrdiff_t row_stride() const { return ptrdiff_t(width_) * channels_; }
  size_t index(int x, int y, int c) const {
    return (size_t(y) * size_t(width_) + size_t(x)) * size_t(channels_) + size_t(c);
  }
  int width_ = 0;
  int height_ = 0;
  int channels_ = 0;
  SampleType type_ = SampleType::u8;
  std::vector<float> samples_;
};

// GL reads pixels back bottom row first; images and image files hold the top row first. These two are the
// one place that turns the one order into the other.
// Reverses the order of the rows (each `row_bytes` long) of `pixels` in place.
void flip_rows(std::span<uint8_t> pixels, size_t row_bytes);
// An 8-bit RGBA image, row 0 at the top, from width x height RGBA8 pixels read back from GL (row 0 at the
// bottom). Throws std::invalid_argument if `rgba` does not hold exactly width x height pixels.
Image image_from_gl_rgba8(std::span<const uint8_t> rgba, int width, int height);

}  // namespace pvtc::compare
