// test support: a JSON file a process writes (metrics.json, status.json, procs.json), read back by a test
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace picket::testing {

// A JSON file's value; an empty object when the file is missing or half written (read it again): a test
// that needs the file says REQUIRE_FALSE(read_json(path).empty()).
nlohmann::json read_json(const std::string& path);

}  // namespace picket::testing
