// the listener in tests/catch_main.cpp: an ODE message fails the test it happens in, unless the test is
// tagged [ode-warnings-expected]
#include <catch2/catch.hpp>

#include "picket/sim/ode_handles.hpp"

using picket::sim::OdeLibrary;

// [!shouldfail]: Catch passes this test only when it fails, here only by the listener's check
TEST_CASE("an ODE message fails the test it was printed in", "[world][ode][!shouldfail]") {
  OdeLibrary ode;
  dMessage(7, "provoked by the test: %s", "guard check");
  CHECK(true);
}

TEST_CASE("a test tagged ode-warnings-expected may make ODE print", "[world][ode][ode-warnings-expected]") {
  OdeLibrary ode;
  dMessage(7, "provoked by the test: %s", "expected");
  CHECK(OdeLibrary::message_count() > 0);
}

TEST_CASE("a test starts without the messages of the tests before it", "[world][ode]") {
  OdeLibrary ode;
  CHECK(OdeLibrary::take_messages().empty());
}
