// The GIF writer against an independent reader (gif_decoder.h).
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "gif_decoder.h"
#include "render/gif.h"

namespace {

using gs::render::Colour;
using gs::render::gif::Encoder;
using gs::render::gif::lzw_encode;
using gs::render::gif::median_cut;
using gs::render::gif::Quantizer;
using gs::render::testing::decode_gif;
using gs::render::testing::lzw_decode;

void expect_round_trip(const std::vector<uint8_t>& in, int mcs) {
  const std::vector<uint8_t> packed = lzw_encode(in.data(), in.size(), mcs);
  const std::vector<uint8_t> out = lzw_decode(packed, mcs);
  ASSERT_EQ(out.size(), in.size()) << "min code size " << mcs;
  EXPECT_TRUE(out == in) << "min code size " << mcs;
}

TEST(GifLzw, RoundTripsRandomDataAtEveryCodeSize) {
  std::mt19937 rng(7);
  for (int mcs = 2; mcs <= 8; ++mcs)
    for (size_t n : {size_t{0}, size_t{1}, size_t{2}, size_t{3}, size_t{255}, size_t{4096}, size_t{70000}}) {
      std::uniform_int_distribution<int> colour(0, (1 << mcs) - 1);
      std::vector<uint8_t> v(n);
      for (auto& x : v) x = static_cast<uint8_t>(colour(rng));
      expect_round_trip(v, mcs);
    }
}

TEST(GifLzw, RoundTripsRunsAndPatterns) {
  // Long runs exercise the "code not yet in the table" case; a slow ramp fills the table with
  // long strings; mixed data makes the table fill and reset many times.
  for (int mcs : {2, 4, 8}) {
    const int k = 1 << mcs;
    std::vector<uint8_t> run(100000, static_cast<uint8_t>(k - 1));
    expect_round_trip(run, mcs);
    std::vector<uint8_t> ramp;
    for (int i = 0; i < 200000; ++i) ramp.push_back(static_cast<uint8_t>((i / 37) % k));
    expect_round_trip(ramp, mcs);
    std::vector<uint8_t> mixed;
    std::mt19937 rng(11);
    for (int i = 0; i < 150000; ++i)
      mixed.push_back(static_cast<uint8_t>(rng() % 3 == 0 ? rng() % k : (i / 5) % k));
    expect_round_trip(mixed, mcs);
  }
}

TEST(GifLzw, CompressesRepetitiveData) {
  std::vector<uint8_t> run(100000, 3);
  EXPECT_LT(lzw_encode(run.data(), run.size(), 8).size(), 2000u);
}

TEST(GifLzw, RejectsIndicesBeyondTheCodeSize) {
  std::vector<uint8_t> v = {0, 1, 4};
  EXPECT_THROW(lzw_encode(v.data(), v.size(), 2), std::exception);
  EXPECT_THROW(lzw_encode(v.data(), v.size(), 1), std::exception);
}

TEST(GifFile, StructureAndFramesDecode) {
  const std::vector<Colour> palette = {Colour(255, 255, 255), Colour(0, 0, 0), Colour(0, 0, 255),
                                       Colour(0, 255, 0), Colour(255, 0, 0)};
  const int w = 47, h = 31;
  std::vector<cv::Mat> frames;
  cv::Mat f(h, w, CV_8U, cv::Scalar(0));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) f.at<uint8_t>(y, x) = static_cast<uint8_t>((x / 5 + y / 3) % 5);
  frames.push_back(f.clone());
  f(cv::Rect(10, 12, 6, 4)).setTo(4);  // a small change
  frames.push_back(f.clone());
  frames.push_back(f.clone());          // no change at all
  f.setTo(2);                           // everything changes
  frames.push_back(f.clone());

  Encoder enc(w, h, palette, 0);
  for (size_t i = 0; i < frames.size(); ++i) enc.add_frame(frames[i], 5 + static_cast<int>(i));
  EXPECT_EQ(enc.frames(), 4);
  const std::string bytes = enc.finish();
  const auto g = decode_gif(bytes);
  EXPECT_EQ(g.width, w);
  EXPECT_EQ(g.height, h);
  EXPECT_TRUE(g.trailer);
  EXPECT_EQ(g.loop, 0);
  ASSERT_EQ(g.palette.size(), 8u);  // padded to a power of two
  for (size_t i = 0; i < palette.size(); ++i) EXPECT_EQ(g.palette[i], palette[i]);
  ASSERT_EQ(g.frames.size(), frames.size());
  for (size_t i = 0; i < frames.size(); ++i) {
    EXPECT_EQ(cv::countNonZero(g.frames[i] != frames[i]), 0) << "frame " << i;
    EXPECT_EQ(g.delays[i], 5 + static_cast<int>(i));
  }
  // Only what changed is stored.
  EXPECT_EQ(g.rects[0], cv::Rect(0, 0, w, h));
  EXPECT_EQ(g.rects[1], cv::Rect(10, 12, 6, 4));
  EXPECT_EQ(g.rects[2].area(), 1);
  EXPECT_EQ(bytes.back(), '\x3B');
}

TEST(GifFile, RejectsBadFramesAndSizes) {
  EXPECT_THROW(Encoder(0, 5, {Colour(0, 0, 0)}), std::exception);
  EXPECT_THROW(Encoder(5, 5, {}), std::exception);
  Encoder enc(4, 4, {Colour(0, 0, 0), Colour(1, 1, 1)});
  cv::Mat bad(4, 4, CV_8U, cv::Scalar(2));  // index beyond a two-colour palette
  EXPECT_THROW(enc.add_frame(bad, 10), std::exception);
}

TEST(GifPalette, MedianCutFindsClusters) {
  std::vector<Colour> samples;
  std::mt19937 rng(3);
  const std::vector<Colour> centres = {Colour(10, 10, 10), Colour(240, 20, 20), Colour(20, 240, 20),
                                       Colour(20, 20, 240)};
  for (int i = 0; i < 4000; ++i) {
    const Colour c = centres[static_cast<size_t>(i % 4)];
    samples.emplace_back(static_cast<uint8_t>(c[0] + rng() % 5), static_cast<uint8_t>(c[1] + rng() % 5),
                         static_cast<uint8_t>(c[2] + rng() % 5));
  }
  // Boxes spanning two clusters are always the widest, so with enough colours every cluster gets
  // its own.
  const auto p = median_cut(samples, 16);
  ASSERT_EQ(p.size(), 16u);
  for (const Colour& c : centres) {
    int best = 1 << 30;
    for (const Colour& q : p) best = std::min(best, static_cast<int>(cv::norm(cv::Vec3i(c) - cv::Vec3i(q), cv::NORM_L2SQR)));
    EXPECT_LT(best, 3 * 5 * 5) << "no palette colour near cluster " << cv::Vec3i(c);
  }
  // Fewer distinct colours than asked for: one entry each.
  EXPECT_EQ(median_cut({Colour(1, 2, 3), Colour(1, 2, 3), Colour(9, 9, 9)}, 16).size(), 2u);
}

TEST(GifPalette, QuantizerKeepsPaletteColoursAndPicksTheNearest) {
  const std::vector<Colour> p = {Colour(0, 0, 0), Colour(200, 30, 30), Colour(31, 119, 180), Colour(255, 255, 255)};
  const Quantizer q(p);
  for (size_t i = 0; i < p.size(); ++i) EXPECT_EQ(q.index(p[i]), i);
  EXPECT_EQ(q.index(Colour(190, 40, 35)), 1);
  EXPECT_EQ(q.index(Colour(240, 240, 250)), 3);
  cv::Mat img(2, 2, CV_8UC3, cv::Scalar(31, 119, 180));
  const cv::Mat idx = q.apply(img);
  EXPECT_EQ(cv::countNonZero(idx != 2), 0);
}

}  // namespace
