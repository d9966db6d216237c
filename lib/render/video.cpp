#include "render/video.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cerrno>
#include <csignal>
#include <cstring>

#include <opencv2/core.hpp>

#include "core/error.h"

extern char** environ;

namespace gs::render {

namespace {

uint8_t clamp_byte(int v) { return static_cast<uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v); }

}  // namespace

std::vector<unsigned char> VideoEncoder::i420(const cv::Mat& bgr) {
  CV_Assert(bgr.type() == CV_8UC3 && bgr.cols % 2 == 0 && bgr.rows % 2 == 0);
  const int w = bgr.cols, h = bgr.rows;
  std::vector<unsigned char> out(static_cast<size_t>(w) * h * 3 / 2);
  unsigned char* y_plane = out.data();
  unsigned char* u_plane = y_plane + static_cast<size_t>(w) * h;
  unsigned char* v_plane = u_plane + static_cast<size_t>(w / 2) * (h / 2);
  // BT.601 limited range in 8-bit fixed point (the coefficients of ITU-R BT.601 scaled by 256).
  for (int r = 0; r < h; ++r) {
    const cv::Vec3b* row = bgr.ptr<cv::Vec3b>(r);
    for (int c = 0; c < w; ++c) {
      const int b = row[c][0], g = row[c][1], red = row[c][2];
      y_plane[static_cast<size_t>(r) * w + c] = clamp_byte(((66 * red + 129 * g + 25 * b + 128) >> 8) + 16);
    }
  }
  for (int r = 0; r < h; r += 2) {
    const cv::Vec3b* a = bgr.ptr<cv::Vec3b>(r);
    const cv::Vec3b* b2 = bgr.ptr<cv::Vec3b>(r + 1);
    for (int c = 0; c < w; c += 2) {
      // Chroma of the 2 × 2 block's mean colour.
      int sum[3] = {0, 0, 0};
      for (int k = 0; k < 3; ++k) sum[k] = a[c][k] + a[c + 1][k] + b2[c][k] + b2[c + 1][k];
      const int b = (sum[0] + 2) / 4, g = (sum[1] + 2) / 4, red = (sum[2] + 2) / 4;
      const size_t i = static_cast<size_t>(r / 2) * (w / 2) + c / 2;
      u_plane[i] = clamp_byte(((-38 * red - 74 * g + 112 * b + 128) >> 8) + 128);
      v_plane[i] = clamp_byte(((112 * red - 94 * g - 18 * b + 128) >> 8) + 128);
    }
  }
  return out;
}

VideoEncoder::VideoEncoder(const std::string& path, const std::string& label, cv::Size size, int fps)
    : label_(label), size_(size), padded_(size.width + size.width % 2, size.height + size.height % 2) {
  log_ = std::tmpfile();
  if (!log_) throw Error(label_, std::string("cannot create a temporary file: ") + std::strerror(errno));
  int fds[2];
  if (::pipe(fds) != 0) {
    std::fclose(log_);
    throw Error(label_, std::string("cannot create a pipe: ") + std::strerror(errno));
  }
  const std::string video_size = std::to_string(padded_.width) + "x" + std::to_string(padded_.height);
  const std::string rate = std::to_string(fps);
  std::vector<std::string> args = {
      "ffmpeg", "-nostdin", "-hide_banner", "-loglevel", "error",
      "-f", "rawvideo", "-pix_fmt", "yuv420p", "-video_size", video_size, "-framerate", rate, "-i", "pipe:0",
      // Flat colours and thin lines: x264's animation tuning keeps them crisp at a low rate.
      "-an", "-c:v", "libx264", "-preset", "medium", "-tune", "animation", "-crf", "28", "-threads", "1",
      "-pix_fmt", "yuv420p", "-colorspace", "smpte170m", "-color_primaries", "smpte170m",
      "-color_trc", "smpte170m", "-color_range", "tv",
      // No encoder version string, no creation time: same frames, same bytes.
      "-fflags", "+bitexact", "-flags", "+bitexact", "-map_metadata", "-1",
      "-movflags", "+faststart", "-f", "mp4", "-y", "file:" + path};  // file: so no name reads as a protocol
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, fds[1]);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fileno(log_), STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, "ffmpeg", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    std::fclose(log_);
    throw Error(label_, std::string("cannot run ffmpeg (Debian's ffmpeg package): ") + std::strerror(rc));
  }
  pid_ = pid;
  pipe_ = fds[1];
  // A write to an ffmpeg that has died must come back as an error, not end this process.
  old_sigpipe_ = std::signal(SIGPIPE, SIG_IGN);
}

VideoEncoder::~VideoEncoder() {
  if (pipe_ >= 0) ::close(pipe_);
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  if (log_) std::fclose(log_);
  if (old_sigpipe_ != SIG_ERR) std::signal(SIGPIPE, old_sigpipe_);
}

void VideoEncoder::fail(const std::string& what) {
  if (pipe_ >= 0) ::close(pipe_);
  pipe_ = -1;
  int status = 0;
  if (pid_ > 0) ::waitpid(pid_, &status, 0);
  pid_ = -1;
  std::string message;
  if (log_) {
    std::rewind(log_);
    char line[512];
    if (std::fgets(line, sizeof line, log_)) message = line;
    while (!message.empty() && (message.back() == '\n' || message.back() == '\r')) message.pop_back();
  }
  throw Error(label_, what + (message.empty() ? "" : ": " + message));
}

void VideoEncoder::add_frame(const cv::Mat& bgr) {
  CV_Assert(bgr.type() == CV_8UC3 && bgr.size() == size_);
  cv::Mat even = bgr;
  if (padded_ != size_)
    cv::copyMakeBorder(bgr, even, 0, padded_.height - size_.height, 0, padded_.width - size_.width,
                       cv::BORDER_CONSTANT, cv::Scalar(255, 255, 255));
  const std::vector<unsigned char> yuv = i420(even);
  size_t done = 0;
  while (done < yuv.size()) {
    const ssize_t n = ::write(pipe_, yuv.data() + done, yuv.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("ffmpeg stopped reading frames");
    done += static_cast<size_t>(n);
  }
  ++frames_;
}

void VideoEncoder::finish() {
  ::close(pipe_);
  pipe_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) fail("ffmpeg failed");
}

}  // namespace gs::render
