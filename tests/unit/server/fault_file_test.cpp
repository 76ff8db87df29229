// the fault file re-read when it changes, and the frames a drop share withholds
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "picket/sim/sensor_faults.hpp"

using namespace picket::sim;
namespace fs = std::filesystem;

namespace {
// a file in a fresh folder under the system temp dir, removed at the end of the test
struct TempFile {
  fs::path dir = fs::temp_directory_path() / ("picket_fault_file_" + std::to_string(::getpid()));
  fs::path path = dir / "faults.txt";
  TempFile() { fs::create_directories(dir); }
  ~TempFile() { fs::remove_all(dir); }
  // writes `text` and stamps it `stamp` seconds after a fixed time (a change the watch sees at once)
  void write(const std::string& text, int stamp) const {
    std::ofstream(path) << text;
    fs::last_write_time(path, fs::file_time_type(std::chrono::seconds(1'700'000'000 + stamp)));
  }
};
}  // namespace

TEST_CASE("the fault file applies when it changes and keeps the faults when it is bad", "[server][faults]") {
  TempFile f;
  FaultFileWatch watch(f.path.string());
  SensorFaults current;
  CHECK_FALSE(watch.poll(current).faults);  // no file yet: nothing, no error

  f.write("latency_ms 3:200\n", 1);
  FaultFileWatch::Change c = watch.poll(current);
  REQUIRE(c.faults);
  CHECK(c.error.empty());
  CHECK(c.faults->for_robot(3).latency_ms == 200.0);
  current = *c.faults;
  CHECK_FALSE(watch.poll(current).faults);  // unchanged

  f.write("latency_ms 3:200\n# same faults\n", 2);
  CHECK_FALSE(watch.poll(current).faults);  // changed file, same faults: nothing to announce

  f.write("drop_pct 250\n", 3);
  c = watch.poll(current);
  CHECK_FALSE(c.faults);
  CHECK_THAT(c.error, Catch::Contains(f.path.string() + ":1"));
  CHECK_FALSE(watch.poll(current).faults);  // the bad file is not read again until it changes

  CHECK_FALSE(FaultFileWatch("").poll(current).faults);
}

TEST_CASE("read_text refuses a file it cannot read, by name", "[server][faults]") {
  CHECK_THROWS_WITH(read_text("/nonexistent/faults.txt"), "/nonexistent/faults.txt: cannot be read");
  TempFile f;
  f.write("a\nb", 1);
  CHECK(read_text(f.path.string()) == "a\nb");
}

TEST_CASE("a drop share withholds about that share of frames, the same ones every run", "[server][faults]") {
  int withheld = 0;
  for (std::uint64_t frame = 0; frame < 10'000; ++frame) withheld += frame_withheld(7, 2, frame, 20.0) ? 1 : 0;
  CHECK(withheld > 1'800);
  CHECK(withheld < 2'200);
  for (std::uint64_t frame = 0; frame < 100; ++frame) {
    CHECK(frame_withheld(7, 2, frame, 20.0) == frame_withheld(7, 2, frame, 20.0));
    CHECK_FALSE(frame_withheld(7, 2, frame, 0.0));
    CHECK(frame_withheld(7, 2, frame, 100.0));
  }
  int differ = 0;  // another robot drops other frames
  for (std::uint64_t frame = 0; frame < 1'000; ++frame) {
    differ += frame_withheld(7, 2, frame, 50.0) != frame_withheld(7, 3, frame, 50.0) ? 1 : 0;
  }
  CHECK(differ > 300);
}
