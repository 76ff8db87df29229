#include "picket/sim/sensor_faults.hpp"

#include <cerrno>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "picket/scenario/random.hpp"

namespace picket::sim {

namespace {

// one `[ID:]VALUE` item
struct Item {
  bool all{true};
  std::uint32_t robot_id{0};
  double value{0.0};
};

double parse_number(const std::string& text, const std::string& what) {
  if (text.empty()) throw std::invalid_argument(what + ": empty value");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) {
    throw std::invalid_argument(what + ": '" + text + "' is not a finite number");
  }
  return v;
}

std::vector<Item> parse_spec(const std::string& spec, double max, const std::string& what) {
  std::vector<Item> items;
  std::stringstream ss(spec);
  std::string part;
  while (std::getline(ss, part, ',')) {
    Item item;
    const auto colon = part.find(':');
    std::string value = part;
    if (colon != std::string::npos) {
      const std::string who = part.substr(0, colon);
      value = part.substr(colon + 1);
      if (who != "all") {
        char* end = nullptr;
        errno = 0;
        const unsigned long id = std::strtoul(who.c_str(), &end, 10);
        if (who.empty() || who[0] == '-' || end != who.c_str() + who.size() || errno == ERANGE || id == 0 ||
            id > 0xffffffffUL) {
          throw std::invalid_argument(what + ": '" + who + "' is not a robot id (1..4294967295) or 'all'");
        }
        item.all = false;
        item.robot_id = static_cast<std::uint32_t>(id);
      }
    }
    item.value = parse_number(value, what);
    if (item.value < 0.0 || item.value > max) {
      throw std::invalid_argument(what + ": " + value + " is outside 0.." + std::to_string(static_cast<int>(max)));
    }
    items.push_back(item);
  }
  if (items.empty()) throw std::invalid_argument(what + ": empty spec");
  return items;
}

std::string format(double v) {
  std::ostringstream ss;
  ss << v;
  return ss.str();
}

}  // namespace

void SensorFaults::set_latency(const std::string& spec, const std::string& origin) {
  for (const Item& i : parse_spec(spec, kMaxLatencyMs, origin)) {
    if (i.all) all_.latency_ms = i.value;
    else robots_[i.robot_id].latency_ms = i.value;
  }
}

void SensorFaults::set_drop(const std::string& spec, const std::string& origin) {
  for (const Item& i : parse_spec(spec, 100.0, origin)) {
    if (i.all) all_.drop_pct = i.value;
    else robots_[i.robot_id].drop_pct = i.value;
  }
}

SensorFaults SensorFaults::parse_file(const std::string& text, const std::string& origin) {
  SensorFaults faults;
  std::stringstream ss(text);
  std::string line;
  for (int n = 1; std::getline(ss, line); ++n) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::stringstream words(line);
    std::string key, spec, extra;
    if (!(words >> key)) continue;
    const std::string where = origin + ":" + std::to_string(n) + ": " + key;
    if (!(words >> spec) || (words >> extra)) throw std::invalid_argument(where + ": expected '" + key + " SPEC'");
    if (key == "latency_ms") {
      faults.set_latency(spec, where);
    } else if (key == "drop_pct") {
      faults.set_drop(spec, where);
    } else {
      throw std::invalid_argument(origin + ":" + std::to_string(n) + ": unknown key '" + key +
                                  "' (latency_ms or drop_pct)");
    }
  }
  return faults;
}

SensorFault SensorFaults::for_robot(std::uint32_t robot_id) const {
  SensorFault f = all_;
  if (auto it = robots_.find(robot_id); it != robots_.end()) {
    // a robot's own values replace the default where they were given
    f.latency_ms = it->second.latency_ms.value_or(f.latency_ms);
    f.drop_pct = it->second.drop_pct.value_or(f.drop_pct);
  }
  return f;
}

bool SensorFaults::none() const {
  if (all_.latency_ms > 0.0 || all_.drop_pct > 0.0) return false;
  for (const auto& [id, f] : robots_) {
    if (f.latency_ms.value_or(0.0) > 0.0 || f.drop_pct.value_or(0.0) > 0.0) return false;
  }
  return true;
}

std::string SensorFaults::describe() const {
  if (none()) return "none";
  std::string latency, drop;
  auto add = [](std::string& out, const std::string& who, std::optional<double> v) {
    if (!v) return;
    out += (out.empty() ? "" : ",") + who + ":" + format(*v);
  };
  if (all_.latency_ms > 0.0) add(latency, "all", all_.latency_ms);
  if (all_.drop_pct > 0.0) add(drop, "all", all_.drop_pct);
  for (const auto& [id, f] : robots_) {
    add(latency, std::to_string(id), f.latency_ms);
    add(drop, std::to_string(id), f.drop_pct);
  }
  std::string out;
  if (!latency.empty()) out += "latency " + latency + " ms";
  if (!drop.empty()) out += std::string(out.empty() ? "" : ", ") + "drop " + drop + " %";
  return out;
}

bool frame_withheld(std::uint64_t scenario_seed, std::uint32_t robot_id, std::uint64_t frame, double drop_pct) {
  if (drop_pct <= 0.0) return false;
  const std::uint64_t z = scenario::derive_seed(scenario::derive_seed(scenario_seed, robot_id), frame);
  return static_cast<double>(z >> 11) * 0x1.0p-53 * 100.0 < drop_pct;
}

std::string read_text(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw std::invalid_argument(path + ": cannot be read");
  std::string text;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
  std::fclose(f);
  return text;
}

FaultFileWatch::Change FaultFileWatch::poll(const SensorFaults& current) {
  if (path_.empty()) return {};
  std::error_code ec;
  const auto mtime = std::filesystem::last_write_time(path_, ec);
  if (ec || mtime == mtime_) return {};
  mtime_ = mtime;
  try {
    SensorFaults next = SensorFaults::parse_file(read_text(path_), path_);
    if (next == current) return {};
    return {std::move(next), {}};
  } catch (const std::exception& e) {
    return {std::nullopt, e.what()};
  }
}

}  // namespace picket::sim
