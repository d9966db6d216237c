#pragma once
// H.264 video through the ffmpeg program (Debian's ffmpeg package), for flight.mp4.
//
// Frames are converted to YUV 4:2:0 here, with integer arithmetic, and piped raw to ffmpeg, which
// only encodes (libx264) and muxes (MP4): no scaler of ffmpeg's runs, whose SIMD paths could
// round differently on another CPU. With one encoder thread and ffmpeg's bitexact flags, the same
// frames give the same bytes for a given ffmpeg / x264 build (x264's assembly is bit-exact with
// its C code; multi-threaded x264 writes its thread count into the stream, hence one thread).
#include <cstdio>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace gs::render {

class VideoEncoder {
 public:
  // Starts ffmpeg writing `path` (an .mp4) at `fps` frames per second; frames must be
  // `size`, CV_8UC3 (odd sizes are padded with white to even ones, as 4:2:0 needs).
  // Throws gs::Error naming `label` when ffmpeg cannot be started.
  VideoEncoder(const std::string& path, const std::string& label, cv::Size size, int fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void add_frame(const cv::Mat& bgr);
  // Ends the stream and waits for ffmpeg; throws gs::Error with ffmpeg's first message line
  // when it failed.
  void finish();
  int frames() const { return frames_; }
  // YUV 4:2:0 (I420: Y plane, then U, then V) of a BGR image of even size, BT.601 limited range.
  static std::vector<unsigned char> i420(const cv::Mat& bgr);

 private:
  [[noreturn]] void fail(const std::string& what);
  std::string label_;
  cv::Size size_, padded_;
  int frames_ = 0;
  int pid_ = -1;
  int pipe_ = -1;
  std::FILE* log_ = nullptr;  // ffmpeg's standard error
  void (*old_sigpipe_)(int) = nullptr;
};

}  // namespace gs::render
