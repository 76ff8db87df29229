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

// Frames go, when ffmpeg is on the PATH, into an ffmpeg child writing a fragmented MP4 (a cut file
// stays playable up to its last fragment, and a killed monitor only closes ffmpeg's input, which
// then ends the file properly); otherwise into OpenCV's mp4v writer (playable only when finished).
class VideoRecorder {
 public:
  // Opens run_dir/topdown.mp4 (ffmpeg fragmented MP4, or OpenCV fourcc mp4v), or if that fails
  // run_dir/topdown.avi (MJPG); throws std::runtime_error when none opens. `use_ffmpeg` false skips ffmpeg.
  VideoRecorder(const std::filesystem::path& run_dir, double fps, cv::Size size, bool use_ffmpeg = true);
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  // Queues a frame (BGR, the size given) for encoding; false, and counted, when the queue is full.
  bool push(cv::Mat frame);
  // Encodes what is queued and closes the file (idempotent).
  void finish();

  // the file's name inside run_dir
  std::string file_name() const { return file_name_; }
  // "mpeg4, fragmented MP4 (ffmpeg)", "mp4v" or "MJPG"
  std::string codec() const { return codec_; }
  // true when the file stays playable if the monitor is killed
  bool fragmented() const { return fragmented_; }
  std::uint64_t frames_written() const;
  std::uint64_t frames_dropped() const;

 private:
  void run();
  bool start_ffmpeg(const std::filesystem::path& file, double fps);
  bool write_ffmpeg(const cv::Mat& frame);
  void close_ffmpeg();

  cv::VideoWriter writer_;
  int ffmpeg_pid_{-1};      // the ffmpeg child, when it encodes
  int ffmpeg_stdin_{-1};    // our end of its input pipe
  bool ffmpeg_failed_{false};
  bool fragmented_{false};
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
