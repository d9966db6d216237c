#include "render/gif.h"

#include <algorithm>
#include <array>
#include <limits>

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace gs::render::gif {

// ---- LZW -------------------------------------------------------------------------------------

namespace {

class BitWriter {
 public:
  explicit BitWriter(std::vector<uint8_t>& out) : out_(out) {}
  void put(uint32_t code, int width) {
    acc_ |= code << bits_;
    bits_ += width;
    while (bits_ >= 8) {
      out_.push_back(static_cast<uint8_t>(acc_ & 0xFFu));
      acc_ >>= 8;
      bits_ -= 8;
    }
  }
  void flush() {
    if (bits_ > 0) out_.push_back(static_cast<uint8_t>(acc_ & 0xFFu));
    acc_ = 0;
    bits_ = 0;
  }

 private:
  std::vector<uint8_t>& out_;
  uint32_t acc_ = 0;
  int bits_ = 0;
};

}  // namespace

std::vector<uint8_t> lzw_encode(const uint8_t* indices, size_t count, int min_code_size) {
  if (min_code_size < 2 || min_code_size > 8) throw Error("gif: LZW minimum code size must be 2..8");
  constexpr int kMaxCodes = 4096;
  const int clear = 1 << min_code_size, end = clear + 1;
  std::vector<uint8_t> out;
  BitWriter bits(out);
  // child[prefix · 256 + k]: the code of string(prefix) + k, 0 when absent (no child is ever 0).
  std::vector<uint16_t> child(static_cast<size_t>(kMaxCodes) * 256, 0);
  std::vector<uint32_t> used;
  used.reserve(kMaxCodes);
  int width = min_code_size + 1, next = end + 1;
  auto reset = [&] {
    for (uint32_t s : used) child[s] = 0;
    used.clear();
    width = min_code_size + 1;
    next = end + 1;
  };
  bits.put(static_cast<uint32_t>(clear), width);
  if (count > 0) {
    if (indices[0] >= clear) throw Error("gif: colour index out of range");
    int prefix = indices[0];
    for (size_t i = 1; i < count; ++i) {
      const int k = indices[i];
      if (k >= clear) throw Error("gif: colour index out of range");
      const uint32_t slot = static_cast<uint32_t>(prefix) * 256 + static_cast<uint32_t>(k);
      if (child[slot]) {
        prefix = child[slot];
        continue;
      }
      bits.put(static_cast<uint32_t>(prefix), width);
      child[slot] = static_cast<uint16_t>(next);
      used.push_back(slot);
      ++next;
      // The decoder adds each entry one code later than we do, so it widens its codes when its
      // table reaches 2^width; our table is one larger by then.
      if (next == (1 << width) + 1 && width < 12) ++width;
      if (next == kMaxCodes) {
        bits.put(static_cast<uint32_t>(clear), width);
        reset();
      }
      prefix = k;
    }
    bits.put(static_cast<uint32_t>(prefix), width);
    // Reading that last code, the decoder adds an entry and may widen once more.
    if (next == (1 << width) && width < 12) ++width;
  }
  bits.put(static_cast<uint32_t>(end), width);
  bits.flush();
  return out;
}

// ---- Palette ---------------------------------------------------------------------------------

std::vector<Colour> median_cut(const std::vector<Colour>& samples, int count) {
  std::vector<Colour> px = samples;
  if (px.empty() || count <= 0) return {};
  struct Box {
    size_t begin, end;
  };
  auto spread = [&](const Box& b, int& channel) {
    std::array<int, 3> lo{255, 255, 255}, hi{0, 0, 0};
    for (size_t i = b.begin; i < b.end; ++i)
      for (int k = 0; k < 3; ++k) lo[k] = std::min<int>(lo[k], px[i][k]), hi[k] = std::max<int>(hi[k], px[i][k]);
    int best = -1;
    for (int k = 0; k < 3; ++k)
      if (hi[k] - lo[k] > best) best = hi[k] - lo[k], channel = k;
    return best;
  };
  std::vector<Box> boxes = {{0, px.size()}};
  while (static_cast<int>(boxes.size()) < count) {
    int pick = -1, pick_channel = 0, widest = 0;
    for (size_t i = 0; i < boxes.size(); ++i) {
      int channel = 0;
      const int s = spread(boxes[i], channel);
      if (s > widest) widest = s, pick = static_cast<int>(i), pick_channel = channel;
    }
    if (pick < 0) break;  // every box holds a single colour
    Box b = boxes[static_cast<size_t>(pick)];
    auto first = px.begin() + static_cast<std::ptrdiff_t>(b.begin), last = px.begin() + static_cast<std::ptrdiff_t>(b.end);
    std::sort(first, last, [&](const Colour& x, const Colour& y) { return x[pick_channel] < y[pick_channel]; });
    // Split at the median, moved off a run of equal values so both halves are non-empty.
    size_t mid = b.begin + (b.end - b.begin) / 2;
    const uint8_t v = px[mid][pick_channel];
    size_t lo = mid, hi = mid;
    while (lo > b.begin && px[lo - 1][pick_channel] == v) --lo;
    while (hi < b.end && px[hi][pick_channel] == v) ++hi;
    mid = (lo > b.begin) ? lo : hi;
    boxes[static_cast<size_t>(pick)] = {b.begin, mid};
    boxes.push_back({mid, b.end});
  }
  std::vector<Colour> out;
  for (const Box& b : boxes) {
    std::array<double, 3> sum{0, 0, 0};
    for (size_t i = b.begin; i < b.end; ++i)
      for (int k = 0; k < 3; ++k) sum[k] += px[i][k];
    const double n = static_cast<double>(b.end - b.begin);
    out.emplace_back(static_cast<uint8_t>(sum[0] / n + 0.5), static_cast<uint8_t>(sum[1] / n + 0.5),
                     static_cast<uint8_t>(sum[2] / n + 0.5));
  }
  return out;
}

namespace {
inline size_t table_key(Colour c) { return (size_t{c[0]} >> 2) << 12 | (size_t{c[1]} >> 2) << 6 | (size_t{c[2]} >> 2); }
}  // namespace

Quantizer::Quantizer(std::vector<Colour> palette) : palette_(std::move(palette)) {
  if (palette_.empty() || palette_.size() > 256) throw Error("gif: a palette has 1 to 256 colours");
  table_.resize(size_t{1} << 18);
  for (size_t key = 0; key < table_.size(); ++key) {
    const Colour centre(static_cast<uint8_t>(((key >> 12) & 63) << 2 | 2), static_cast<uint8_t>(((key >> 6) & 63) << 2 | 2),
                        static_cast<uint8_t>((key & 63) << 2 | 2));
    table_[key] = nearest(centre);
  }
  for (size_t i = 0; i < palette_.size(); ++i) table_[table_key(palette_[i])] = static_cast<uint8_t>(i);
}

uint8_t Quantizer::nearest(Colour c) const {
  int best = std::numeric_limits<int>::max();
  uint8_t pick = 0;
  for (size_t i = 0; i < palette_.size(); ++i) {
    int d = 0;
    for (int k = 0; k < 3; ++k) d += (c[k] - palette_[i][k]) * (c[k] - palette_[i][k]);
    if (d < best) best = d, pick = static_cast<uint8_t>(i);
  }
  return pick;
}

uint8_t Quantizer::index(Colour c) const { return table_[table_key(c)]; }

cv::Mat Quantizer::apply(const cv::Mat& bgr) const {
  CV_Assert(bgr.type() == CV_8UC3);
  cv::Mat out(bgr.rows, bgr.cols, CV_8U);
  for (int r = 0; r < bgr.rows; ++r) {
    const Colour* src = bgr.ptr<Colour>(r);
    uint8_t* dst = out.ptr<uint8_t>(r);
    for (int c = 0; c < bgr.cols; ++c) dst[c] = table_[table_key(src[c])];
  }
  return out;
}

// ---- File ------------------------------------------------------------------------------------

Encoder::Encoder(int width, int height, std::vector<Colour> palette, int loop) : width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 65535 || height > 65535) throw Error("gif: frame size out of range");
  if (palette.empty() || palette.size() > 256) throw Error("gif: a palette has 1 to 256 colours");
  bits_ = 1;
  while ((size_t{1} << bits_) < palette.size()) ++bits_;
  out_ = "GIF89a";
  put16(width);
  put16(height);
  out_ += static_cast<char>(0x80 | (7 << 4) | (bits_ - 1));  // global table, 8-bit source, its size
  out_ += '\0';                                                 // background colour index
  out_ += '\0';                                                 // no aspect ratio
  for (size_t i = 0; i < (size_t{1} << bits_); ++i) {
    const Colour c = i < palette.size() ? palette[i] : Colour(0, 0, 0);
    out_ += static_cast<char>(c[2]);  // R
    out_ += static_cast<char>(c[1]);  // G
    out_ += static_cast<char>(c[0]);  // B
  }
  out_ += "\x21\xFF\x0B";
  out_ += "NETSCAPE2.0";
  out_ += "\x03\x01";
  put16(loop);
  out_ += '\0';
}

void Encoder::put16(int v) {
  out_ += static_cast<char>(v & 0xFF);
  out_ += static_cast<char>((v >> 8) & 0xFF);
}

void Encoder::add_frame(const cv::Mat& indices, int delay_cs) {
  if (finished_) throw Error("gif: frame added after finish()");
  CV_Assert(indices.type() == CV_8U && indices.cols == width_ && indices.rows == height_);
  for (int r = 0; r < indices.rows; ++r) {
    const uint8_t* p = indices.ptr<uint8_t>(r);
    for (int c = 0; c < indices.cols; ++c)
      if (p[c] >> bits_) throw Error("gif: colour index beyond the palette");
  }
  // Only the rectangle that differs from the previous frame (1 × 1 when nothing changed).
  cv::Rect box(0, 0, width_, height_);
  if (!previous_.empty()) {
    cv::Mat diff;
    cv::compare(indices, previous_, diff, cv::CMP_NE);
    box = cv::boundingRect(diff);
    if (box.area() == 0) box = cv::Rect(0, 0, 1, 1);
  }
  previous_ = indices.clone();
  out_ += "\x21\xF9\x04";
  out_ += static_cast<char>(1 << 2);  // disposal 1: leave the frame in place; no transparency
  put16(std::clamp(delay_cs, 0, 65535));
  out_ += '\0';
  out_ += '\0';
  out_ += '\x2C';
  put16(box.x);
  put16(box.y);
  put16(box.width);
  put16(box.height);
  out_ += '\0';  // no local colour table, not interlaced
  const int min_code = std::max(2, bits_);
  out_ += static_cast<char>(min_code);
  cv::Mat roi = indices(box).clone();  // continuous
  const std::vector<uint8_t> data = lzw_encode(roi.ptr<uint8_t>(0), roi.total(), min_code);
  for (size_t i = 0; i < data.size(); i += 255) {
    const size_t n = std::min<size_t>(255, data.size() - i);
    out_ += static_cast<char>(n);
    out_.append(reinterpret_cast<const char*>(data.data() + i), n);
  }
  out_ += '\0';
  ++frames_;
}

std::string Encoder::finish() {
  if (finished_) throw Error("gif: finish() called twice");
  finished_ = true;
  out_ += '\x3B';
  return std::move(out_);
}

}  // namespace gs::render::gif
