#include "json_file.hpp"

#include <fstream>

namespace picket::testing {

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nlohmann::json::object();
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nlohmann::json::object();  // being rewritten: try again
  }
}

}  // namespace picket::testing
