#include "picket/wire/error.hpp"

namespace picket::wire {

std::string return_code_name(dds_return_t rc) {
  switch (rc) {
    case DDS_RETCODE_OK: return "OK";
    case DDS_RETCODE_ERROR: return "ERROR";
    case DDS_RETCODE_UNSUPPORTED: return "UNSUPPORTED";
    case DDS_RETCODE_BAD_PARAMETER: return "BAD_PARAMETER";
    case DDS_RETCODE_PRECONDITION_NOT_MET: return "PRECONDITION_NOT_MET";
    case DDS_RETCODE_OUT_OF_RESOURCES: return "OUT_OF_RESOURCES";
    case DDS_RETCODE_NOT_ENABLED: return "NOT_ENABLED";
    case DDS_RETCODE_IMMUTABLE_POLICY: return "IMMUTABLE_POLICY";
    case DDS_RETCODE_INCONSISTENT_POLICY: return "INCONSISTENT_POLICY";
    case DDS_RETCODE_ALREADY_DELETED: return "ALREADY_DELETED";
    case DDS_RETCODE_TIMEOUT: return "TIMEOUT";
    case DDS_RETCODE_NO_DATA: return "NO_DATA";
    case DDS_RETCODE_ILLEGAL_OPERATION: return "ILLEGAL_OPERATION";
    case DDS_RETCODE_NOT_ALLOWED_BY_SECURITY: return "NOT_ALLOWED_BY_SECURITY";
    default: {
      const char* s = dds_strretcode(rc);
      return s != nullptr ? s : "code " + std::to_string(rc);
    }
  }
}

static std::string format_error(std::string_view call, std::string_view subject, dds_return_t code) {
  std::string msg(call);
  if (!subject.empty()) {
    msg += "(";
    msg += subject;
    msg += ")";
  }
  msg += ": ";
  msg += return_code_name(code);
  return msg;
}

DdsError::DdsError(std::string_view call, std::string_view subject, dds_return_t code)
    : std::runtime_error(format_error(call, subject, code)), code_(code) {}

dds_return_t check(dds_return_t rc, std::string_view call, std::string_view subject) {
  if (rc < 0) throw DdsError(call, subject, rc);
  return rc;
}

}  // namespace picket::wire
