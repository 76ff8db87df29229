// writes the top-down video on a thread of its own, so encoding never holds up the truth readers
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace picket::monitor {

class VideoRecorder {
 public:
  // Opens run_dir/topdown.mp4 (fourcc mp4v), or if that fails run_dir/topdown.avi (MJPG); throws
  // std::runtime_error when neither opens.
  VideoRecorder(const std::filesystem::path& run_dir, double fps, cv::Size size);
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  // Queues a frame (BGR, the size given) for encoding; false, and counted, when the queue is full.
  bool push(cv::Mat frame);
  // Encodes what is queued and closes the file (idempotent).
  void finish();

  // the file's name inside run_dir
  std::string file_name() const { return file_name_; }
  // "mp4v" or "MJPG"
  std::string codec() const { return codec_; }
  std::uint64_t frames_written() const;
  std::uint64_t frames_dropped() const;

 private:
  void run();

  cv::VideoWriter writer_;
  cv::Size size_;
  std::string file_name_;
  std::string codec_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<cv::Mat> queue_;
  bool closing_{false};
  std::uint64_t written_{0};
  std::uint64_t dropped_{0};
  std::thread worker_;
};

}  // namespace picket::monitor
