#pragma once
// A minimal GIF89a reader for the tests, written from the format's description and independent of
// lib/render/gif.cpp: header, global palette, extensions (loop, graphic control), image
// descriptors with their LZW data, trailer. Frames are composited (disposal "leave in place").
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace gs::render::testing {

// GIF's LZW, decoded: throws std::runtime_error on a malformed stream.
inline std::vector<uint8_t> lzw_decode(const std::vector<uint8_t>& data, int min_code_size) {
  const int clear = 1 << min_code_size, end = clear + 1;
  std::vector<std::vector<uint8_t>> table;
  auto reset = [&] {
    table.assign(static_cast<size_t>(end + 1), {});
    for (int i = 0; i < clear; ++i) table[static_cast<size_t>(i)] = {static_cast<uint8_t>(i)};
  };
  reset();
  int width = min_code_size + 1;
  size_t bitpos = 0;
  auto read = [&]() -> int {
    int code = 0;
    for (int b = 0; b < width; ++b, ++bitpos) {
      if (bitpos / 8 >= data.size()) throw std::runtime_error("LZW data ends before the end code");
      code |= ((data[bitpos / 8] >> (bitpos % 8)) & 1) << b;
    }
    return code;
  };
  std::vector<uint8_t> out;
  int prev = -1;
  bool first = true;
  for (;;) {
    const int code = read();
    if (first && code != clear) throw std::runtime_error("LZW data does not start with a clear code");
    first = false;
    if (code == clear) {
      reset();
      width = min_code_size + 1;
      prev = -1;
      continue;
    }
    if (code == end) break;
    std::vector<uint8_t> entry;
    if (prev < 0) {
      if (code >= clear) throw std::runtime_error("first code after clear is not a colour");
      entry = table[static_cast<size_t>(code)];
    } else {
      if (code < static_cast<int>(table.size())) {
        entry = table[static_cast<size_t>(code)];
      } else if (code == static_cast<int>(table.size())) {
        entry = table[static_cast<size_t>(prev)];
        entry.push_back(entry.front());
      } else {
        throw std::runtime_error("LZW code " + std::to_string(code) + " beyond the table");
      }
      if (table.size() < 4096) {
        std::vector<uint8_t> added = table[static_cast<size_t>(prev)];
        added.push_back(entry.front());
        table.push_back(std::move(added));
        if (static_cast<int>(table.size()) == (1 << width) && width < 12) ++width;
      }
    }
    out.insert(out.end(), entry.begin(), entry.end());
    prev = code;
  }
  return out;
}

struct DecodedGif {
  int width = 0, height = 0;
  std::vector<cv::Vec3b> palette;  // B, G, R
  int loop = -1;                   // NETSCAPE2.0 loop count, -1 when absent
  std::vector<cv::Mat> frames;     // composited index images, CV_8U
  std::vector<cv::Rect> rects;     // the rectangle each frame stored
  std::vector<int> delays;         // hundredths of a second
  bool trailer = false;
};

inline DecodedGif decode_gif(const std::string& bytes) {
  DecodedGif g;
  size_t pos = 0;
  auto need = [&](size_t n) {
    if (pos + n > bytes.size()) throw std::runtime_error("GIF ends early at byte " + std::to_string(pos));
  };
  auto u8 = [&]() -> int {
    need(1);
    return static_cast<uint8_t>(bytes[pos++]);
  };
  auto u16 = [&]() {
    const int lo = u8();
    return lo | (u8() << 8);
  };
  auto sub_blocks = [&]() {
    std::vector<uint8_t> data;
    for (int n = u8(); n != 0; n = u8()) {
      need(static_cast<size_t>(n));
      data.insert(data.end(), bytes.begin() + static_cast<std::ptrdiff_t>(pos),
                  bytes.begin() + static_cast<std::ptrdiff_t>(pos) + n);
      pos += static_cast<size_t>(n);
    }
    return data;
  };
  need(6);
  if (bytes.compare(0, 6, "GIF89a") != 0) throw std::runtime_error("not a GIF89a header");
  pos = 6;
  g.width = u16();
  g.height = u16();
  const int packed = u8();
  u8();  // background
  u8();  // aspect
  if (packed & 0x80) {
    const int n = 1 << ((packed & 7) + 1);
    for (int i = 0; i < n; ++i) {
      const int r = u8(), gr = u8(), b = u8();
      g.palette.emplace_back(static_cast<uint8_t>(b), static_cast<uint8_t>(gr), static_cast<uint8_t>(r));
    }
  }
  cv::Mat canvas(g.height, g.width, CV_8U, cv::Scalar(0));
  int delay = 0;
  for (;;) {
    const int block = u8();
    if (block == 0x3B) {
      g.trailer = true;
      break;
    }
    if (block == 0x21) {
      const int label = u8();
      std::vector<uint8_t> data = sub_blocks();
      // Sub-blocks joined: "NETSCAPE2.0", then 1, loop count (little-endian).
      if (label == 0xFF && data.size() == 11 + 3 && std::string(data.begin(), data.begin() + 11) == "NETSCAPE2.0" &&
          data[11] == 1)
        g.loop = data[12] | (data[13] << 8);
      if (label == 0xF9 && data.size() == 4) delay = data[1] | (data[2] << 8);
      continue;
    }
    if (block != 0x2C) throw std::runtime_error("unknown block " + std::to_string(block));
    cv::Rect r;
    r.x = u16();
    r.y = u16();
    r.width = u16();
    r.height = u16();
    const int ipacked = u8();
    if (ipacked & 0x80) throw std::runtime_error("local colour tables are not expected");
    if ((r & cv::Rect(0, 0, g.width, g.height)) != r) throw std::runtime_error("frame outside the screen");
    const int mcs = u8();
    const std::vector<uint8_t> pixels = lzw_decode(sub_blocks(), mcs);
    if (pixels.size() != static_cast<size_t>(r.area())) throw std::runtime_error("frame pixel count is wrong");
    for (int y = 0; y < r.height; ++y)
      for (int x = 0; x < r.width; ++x) canvas.at<uint8_t>(r.y + y, r.x + x) = pixels[static_cast<size_t>(y * r.width + x)];
    g.frames.push_back(canvas.clone());
    g.rects.push_back(r);
    g.delays.push_back(delay);
  }
  return g;
}

}  // namespace gs::render::testing
