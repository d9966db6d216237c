#pragma once
// A small GIF89a writer (OpenCV has none here): one global palette of up to 256 colours, the
// NETSCAPE2.0 loop extension, LZW-compressed frames of which only the rectangle that changed since
// the previous frame is stored (disposal "do not dispose").
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "render/style.h"

namespace gs::render::gif {

// GIF's variable-length LZW of colour indices (each < 2^min_code_size): clear code first, code
// width from min_code_size + 1 up to 12 bits, a clear code whenever the table fills, the end code
// last; bits packed least significant first. Returns the packed bytes (not yet in sub-blocks).
// min_code_size ∈ [2, 8].
std::vector<uint8_t> lzw_encode(const uint8_t* indices, size_t count, int min_code_size);

// Up to `count` colours representing `samples` (median cut over the box of largest spread, each box
// replaced by its mean).
std::vector<Colour> median_cut(const std::vector<Colour>& samples, int count);

// Maps BGR pixels to the nearest palette entry (squared RGB distance) through a table of 2^18
// entries (6 bits per channel; a pixel equal to a palette colour always maps to that entry).
class Quantizer {
 public:
  explicit Quantizer(std::vector<Colour> palette);
  uint8_t index(Colour c) const;
  cv::Mat apply(const cv::Mat& bgr) const;  // CV_8UC3 → CV_8U indices
  const std::vector<Colour>& palette() const { return palette_; }

 private:
  uint8_t nearest(Colour c) const;
  std::vector<Colour> palette_;
  std::vector<uint8_t> table_;
};

class Encoder {
 public:
  // width, height ∈ [1, 65535]; 1..256 colours; loop = 0 repeats forever.
  Encoder(int width, int height, std::vector<Colour> palette, int loop = 0);
  // One frame of palette indices (CV_8U, width × height), shown for delay_cs hundredths of a second.
  void add_frame(const cv::Mat& indices, int delay_cs);
  // The whole file; the encoder is spent afterwards.
  std::string finish();
  int frames() const { return frames_; }

 private:
  void put16(int v);
  int width_, height_, bits_;
  std::string out_;
  cv::Mat previous_;
  int frames_ = 0;
  bool finished_ = false;
};

}  // namespace gs::render::gif
