// the "key value" lines picket-secure-probe prints, as the security tests read them
#pragma once

#include <catch2/catch.hpp>
#include <map>
#include <sstream>
#include <string>

namespace picket::testing {

// "key value" lines (the first space splits) of a probe's output
inline std::map<std::string, std::string> parse_probe_lines(const std::string& text) {
  std::map<std::string, std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto sp = line.find(' ');
    if (sp != std::string::npos) out[line.substr(0, sp)] = line.substr(sp + 1);
  }
  return out;
}

// the number a probe printed for `key`; fails the test when it printed none
inline long probe_num(const std::map<std::string, std::string>& m, const std::string& key) {
  const auto it = m.find(key);
  if (it == m.end()) FAIL("probe printed no '" << key << "'");
  return std::stol(it->second);
}

}  // namespace picket::testing
