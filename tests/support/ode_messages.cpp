// ODE's captured messages as a source for the listener in tests/catch_main.cpp; linked into every test
// executable that links the world (picket_add_test finds them)
#include "library_messages.hpp"
#include "picket/sim/ode_handles.hpp"

namespace {
[[maybe_unused]] const bool registered =
    picket::test::register_message_source({"ODE", &picket::sim::OdeLibrary::take_messages});
}  // namespace
