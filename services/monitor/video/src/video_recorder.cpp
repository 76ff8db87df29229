#include "picket/monitor/video_recorder.hpp"

#include <spdlog/spdlog.h>

#include <stdexcept>

namespace picket::monitor {
namespace {

// frames waiting for the encoder at most (about 4 s of truth); beyond, frames are dropped
constexpr std::size_t kMaxQueuedFrames = 64;

}  // namespace

VideoRecorder::VideoRecorder(const std::filesystem::path& run_dir, double fps, cv::Size size) : size_(size) {
  const std::filesystem::path mp4 = run_dir / "topdown.mp4";
  if (writer_.open(mp4.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, size) && writer_.isOpened()) {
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
    writer_.write(frame);
    std::lock_guard<std::mutex> lock(mutex_);
    ++written_;
  }
}

void VideoRecorder::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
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
