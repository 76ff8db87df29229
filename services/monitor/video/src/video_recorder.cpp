#include "picket/monitor/video_recorder.hpp"

#include <spdlog/spdlog.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <stdexcept>
#include <thread>
#include <vector>

extern char** environ;

namespace picket::monitor {
namespace {

// frames waiting for the encoder at most (about 4 s of truth); beyond, frames are dropped
constexpr std::size_t kMaxQueuedFrames = 64;
// a key frame (and so a fragment) every this many frames: at most this much is lost when cut
constexpr int kFramesPerFragment = 16;
// how long ffmpeg may take to end the file once its input is closed
constexpr auto kFfmpegCloseTimeout = std::chrono::seconds(20);

// the first directory on PATH holding an executable `name`, or empty
std::string find_on_path(const char* name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string candidate = dirs.substr(start, end - start) + "/" + name;
    if (end > start && ::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return {};
}

}  // namespace

bool VideoRecorder::start_ffmpeg(const std::filesystem::path& file, double fps) {
  const std::string ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty()) return false;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return false;
  const std::string log = (file.parent_path() / "video.log").string();
  const std::vector<std::string> args{ffmpeg, "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
                                      "-f", "rawvideo", "-pix_fmt", "bgr24",
                                      "-s", std::to_string(size_.width) + "x" + std::to_string(size_.height),
                                      "-r", std::to_string(fps), "-i", "pipe:0",
                                      "-c:v", "mpeg4", "-q:v", "5", "-g", std::to_string(kFramesPerFragment),
                                      "-movflags", "frag_keyframe+empty_moov+default_base_moof",
                                      "-f", "mp4", file.string()};
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // its own process group (a signal to the monitor's group does not cut the file) and no blocked signals
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETPGROUP);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, ffmpeg.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    return false;
  }
  ffmpeg_pid_ = pid;
  ffmpeg_stdin_ = fds[1];
  return true;
}

bool VideoRecorder::write_ffmpeg(const cv::Mat& frame) {
  if (ffmpeg_failed_) return false;
  const cv::Mat packed = frame.isContinuous() ? frame : frame.clone();
  const auto* data = packed.ptr<unsigned char>();
  std::size_t left = packed.total() * packed.elemSize();
  while (left > 0) {
    const ssize_t n = ::write(ffmpeg_stdin_, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ffmpeg_failed_ = true;  // ffmpeg died (see video.log): the file holds what it wrote
      spdlog::warn("video: ffmpeg stopped taking frames (see video.log)");
      return false;
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  return true;
}

void VideoRecorder::close_ffmpeg() {
  if (ffmpeg_stdin_ >= 0) {
    ::close(ffmpeg_stdin_);
    ffmpeg_stdin_ = -1;
  }
  if (ffmpeg_pid_ <= 0) return;
  const auto deadline = std::chrono::steady_clock::now() + kFfmpegCloseTimeout;
  for (;;) {
    int status = 0;
    const pid_t r = ::waitpid(ffmpeg_pid_, &status, WNOHANG);
    if (r == ffmpeg_pid_ || (r < 0 && errno != EINTR)) break;
    if (std::chrono::steady_clock::now() >= deadline) {
      spdlog::warn("video: ffmpeg did not end within {} s; stopping it", kFfmpegCloseTimeout.count());
      ::kill(ffmpeg_pid_, SIGKILL);
      ::waitpid(ffmpeg_pid_, &status, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ffmpeg_pid_ = -1;
}

VideoRecorder::VideoRecorder(const std::filesystem::path& run_dir, double fps, cv::Size size, bool use_ffmpeg)
    : size_(size) {
  const std::filesystem::path mp4 = run_dir / "topdown.mp4";
  if (use_ffmpeg && start_ffmpeg(mp4, fps)) {
    file_name_ = mp4.filename().string();
    codec_ = "mpeg4, fragmented MP4 (ffmpeg)";
    fragmented_ = true;
  } else if (writer_.open(mp4.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, size) && writer_.isOpened()) {
    file_name_ = mp4.filename().string();
    codec_ = "mp4v";
  } else {
    const std::filesystem::path avi = run_dir / "topdown.avi";
    spdlog::warn("video: cannot open {} with fourcc mp4v; falling back to MJPG in {}", mp4.string(), avi.string());
    if (!writer_.open(avi.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, size) || !writer_.isOpened()) {
      throw std::runtime_error("cannot open a video writer for " + mp4.string() + " (mp4v) or " + avi.string() + " (MJPG)");
    }
    file_name_ = avi.filename().string();
    codec_ = "MJPG";
  }
  worker_ = std::thread([this] { run(); });
}

VideoRecorder::~VideoRecorder() {
  try {
    finish();
  } catch (...) {
  }
}

bool VideoRecorder::push(cv::Mat frame) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (closing_ || queue_.size() >= kMaxQueuedFrames || frame.size() != size_ || frame.type() != CV_8UC3) {
    ++dropped_;
    return false;
  }
  queue_.push_back(std::move(frame));
  wake_.notify_one();
  return true;
}

void VideoRecorder::run() {
  for (;;) {
    cv::Mat frame;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;  // closing and drained
      frame = std::move(queue_.front());
      queue_.pop_front();
    }
    const bool ok = ffmpeg_stdin_ >= 0 ? write_ffmpeg(frame) : (writer_.write(frame), true);
    std::lock_guard<std::mutex> lock(mutex_);
    if (ok) ++written_;
    else ++dropped_;
  }
}

void VideoRecorder::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
  close_ffmpeg();
  if (writer_.isOpened()) writer_.release();
}

std::uint64_t VideoRecorder::frames_written() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return written_;
}

std::uint64_t VideoRecorder::frames_dropped() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return dropped_;
}

}  // namespace picket::monitor
