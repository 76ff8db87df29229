// picket-sim's options as typed: each refusal names the option
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>

#include "picket/sim/server_options.hpp"

using picket::sim::ServerOptions;
using picket::sim::validate;

TEST_CASE("the default options are valid", "[server][options]") { CHECK_NOTHROW(validate(ServerOptions{})); }

TEST_CASE("each out-of-range option is refused by name", "[server][options]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    std::function<void(ServerOptions&)> set;
    const char* named;
  };
  const std::vector<Case> cases{
      {[&](ServerOptions& o) { o.rtf = nan; }, "--rtf"},
      {[](ServerOptions& o) { o.rtf = 0.0; }, "--rtf"},
      {[](ServerOptions& o) { o.rtf = 1001.0; }, "--rtf"},
      {[&](ServerOptions& o) { o.duration_s = inf; }, "--duration"},
      {[](ServerOptions& o) { o.duration_s = -1.0; }, "--duration"},
      {[](ServerOptions& o) { o.wait_robots_timeout_s = 0.0; }, "--wait-robots-timeout"},
      {[&](ServerOptions& o) { o.wait_truth_readers_timeout_s = nan; }, "--wait-truth-readers-timeout"},
      {[](ServerOptions& o) { o.lockstep_timeout_s = -0.1; }, "--lockstep-timeout"},
      {[&](ServerOptions& o) { o.progress_period_s = inf; }, "--progress-period"},
      {[](ServerOptions& o) { o.sensor_threads = 65; }, "--sensor-threads"},
      {[](ServerOptions& o) { o.wait_robots = -1; }, "--wait-robots"},
      {[](ServerOptions& o) { o.wait_robots = 10'001; }, "--wait-robots"},
      {[](ServerOptions& o) { o.wait_truth_readers = 1'001; }, "--wait-truth-readers"},
  };
  for (const Case& c : cases) {
    ServerOptions o;
    c.set(o);
    CHECK_THROWS_WITH(validate(o), Catch::StartsWith(std::string(c.named) + " must"));
  }
  ServerOptions edge;
  edge.rtf = 1000.0;
  edge.sensor_threads = 64;
  edge.wait_robots = 10'000;
  edge.duration_s = 0.0;
  CHECK_NOTHROW(validate(edge));
}
