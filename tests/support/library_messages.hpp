// warnings a library captures instead of printing (ODE's), drained around every test by the listener in
// tests/catch_main.cpp: a test during which one was captured fails and names it, unless it is tagged
// [ode-warnings-expected]
#pragma once

#include <string>
#include <vector>

namespace picket::test {

// one library's captured messages
struct MessageSource {
  const char* name;                     // "ODE"
  std::vector<std::string> (*take)();   // the messages not yet taken, oldest first
};

// The tag a test carries when a library's warnings are what it tests (without brackets).
inline constexpr const char* kMessagesExpectedTag = "ode-warnings-expected";

// Adds a source (from a static initialiser of a test-support object); returns true.
bool register_message_source(MessageSource source);
// Every source registered in this executable.
const std::vector<MessageSource>& message_sources();

}  // namespace picket::test
