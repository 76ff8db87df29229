// the one Catch2 main shared by every test executable, and the listener every test runs under: a test
// during which a library printed a warning (ODE's LCP failures, ...) fails and names the message, unless it
// is tagged [ode-warnings-expected] (what library warnings go to in the sim: its health events)
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <algorithm>

#include "library_messages.hpp"

namespace picket::test {

namespace {
std::vector<MessageSource>& sources() {
  static std::vector<MessageSource> instance;
  return instance;
}
}  // namespace

bool register_message_source(MessageSource source) {
  sources().push_back(source);
  return true;
}

const std::vector<MessageSource>& message_sources() { return sources(); }

namespace {

class LibraryMessageGuard : public Catch::TestEventListenerBase {
 public:
  using TestEventListenerBase::TestEventListenerBase;

  void testCaseStarting(const Catch::TestCaseInfo& info) override {
    expected_ = std::find(info.lcaseTags.begin(), info.lcaseTags.end(), kMessagesExpectedTag) != info.lcaseTags.end();
    for (const MessageSource& s : message_sources()) s.take();  // from before this test: not its own
    depth_ = 0;
  }
  void sectionStarting(const Catch::SectionInfo&) override { ++depth_; }
  // the test case's own section ends once per run of its body (once per leaf SECTION): still inside the
  // test, so a failure here counts against it
  void sectionEnded(const Catch::SectionStats&) override {
    if (--depth_ != 0) return;
    for (const MessageSource& s : message_sources()) {
      for (const std::string& m : s.take()) {
        if (!expected_) FAIL_CHECK(s.name << " printed a message during this test (tag it [" << kMessagesExpectedTag
                                          << "] if that is what it tests): " << m);
      }
    }
  }

 private:
  bool expected_{false};
  int depth_{0};
};

CATCH_REGISTER_LISTENER(LibraryMessageGuard)

}  // namespace
}  // namespace picket::test
