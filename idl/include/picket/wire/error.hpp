// errors from the Cyclone C API, with the call's name and what it was acting on
#pragma once

#include <dds/dds.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace picket::wire {

// a failed DDS call: "dds_create_writer(robot/3/wheels): BAD_PARAMETER"
class DdsError : public std::runtime_error {
 public:
  DdsError(std::string_view call, std::string_view subject, dds_return_t code);
  dds_return_t code() const { return code_; }

 private:
  dds_return_t code_;
};

// Returns `rc` when it is not an error; otherwise throws DdsError naming `call` and `subject`.
dds_return_t check(dds_return_t rc, std::string_view call, std::string_view subject = {});

// Formats a DDS return code as its name ("BAD_PARAMETER").
std::string return_code_name(dds_return_t rc);

}  // namespace picket::wire
