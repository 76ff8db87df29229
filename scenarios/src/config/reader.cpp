// the strict configuration reader: typed values with file, key and line; one document, no tags
#include "picket/config/reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace picket::config {
namespace {

// "got '...'" stays readable even when someone pastes a whole section in the wrong place
constexpr std::size_t kMaxDescribedChars = 60;
// a suggestion further than this many edits away is more confusing than helpful
constexpr std::size_t kMaxSuggestionEdits = 3;

int line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

// yaml-cpp tags a quoted scalar "!" and an untagged node "?"; anything else was written as a tag
bool is_quoted(const YAML::Node& node) { return node.Tag() == "!"; }

std::string describe_inner(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return node.Scalar();
    case YAML::NodeType::Sequence: {
      std::string out = "[";
      for (std::size_t i = 0; i < node.size(); ++i) {
        out += (i ? ", " : "") + describe_inner(node[i]);
        if (out.size() > kMaxDescribedChars) break;
      }
      return out + "]";
    }
    case YAML::NodeType::Map: {
      std::string out = "{";
      bool first = true;
      for (const auto& entry : node) {
        out += (first ? "" : ", ") + describe_inner(entry.first) + ": " + describe_inner(entry.second);
        first = false;
        if (out.size() > kMaxDescribedChars) break;
      }
      return out + "}";
    }
    default:
      return "";
  }
}

std::string list_keys(const std::vector<std::string_view>& keys) {
  std::string out;
  for (const auto key : keys) out += (out.empty() ? "" : ", ") + std::string(key);
  return out;
}

// a tag changes what a value means (!!str 5 is the string "5"): refuse it wherever it is, with an
// explicit stack so a deep file cannot overflow ours
void refuse_tags(const YAML::Node& root, const std::string& label) {
  std::vector<YAML::Node> pending{root};
  while (!pending.empty()) {
    const YAML::Node node = pending.back();
    pending.pop_back();
    if (!node.IsDefined()) continue;
    const std::string& tag = node.Tag();
    const bool plain = tag.empty() || tag == "?" || (tag == "!" && node.IsScalar());
    if (!plain) {
      throw ConfigError(label, line_of(node), "",
                        "YAML tag '" + tag + "' is not accepted: write the value plainly (numbers unquoted)");
    }
    if (node.IsMap()) {
      for (const auto& entry : node) {
        pending.push_back(entry.first);
        pending.push_back(entry.second);
      }
    } else if (node.IsSequence()) {
      for (const auto& item : node) pending.push_back(item);
    }
  }
}

}  // namespace

bool Range::contains(double value) const {
  if (!std::isfinite(value)) return false;
  const bool low_ok = lower_open ? value > lower : value >= lower;
  const bool high_ok = upper_open ? value < upper : value <= upper;
  return low_ok && high_ok;
}

std::string Range::text() const {
  const bool low = std::isfinite(lower);
  const bool high = std::isfinite(upper);
  if (low && high) {
    return std::string("in ") + (lower_open ? "(" : "[") + format_number(lower) + ", " + format_number(upper) +
           (upper_open ? ")" : "]");
  }
  if (low) return (lower_open ? "> " : ">= ") + format_number(lower);
  if (high) return (upper_open ? "< " : "<= ") + format_number(upper);
  return "";
}

std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value);
  return buffer;
}

std::string join(std::string_view section, std::string_view key) {
  std::string out(section);
  if (!out.empty() && !key.empty() && key.front() != '[') out += '.';
  out += key;
  return out;
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  std::string text = describe_inner(node);
  if (text.size() > kMaxDescribedChars) text = text.substr(0, kMaxDescribedChars) + "...";
  return "'" + text + "'";
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

Value::Value(std::shared_ptr<const std::string> file, YAML::Node node, std::string key, int line)
    : file_(std::move(file)), node_(std::move(node)), key_(std::move(key)), line_(line) {}

void Value::fail(const std::string& message) const { throw ConfigError(*file_, line_, key_, message); }

void Value::fail(const Problem& problem) const { throw ConfigError(*file_, line_, problem.key, problem.message); }

void Value::expected(const std::string& what) const {
  const std::string quoted = node_.IsScalar() && is_quoted(node_) ? "the quoted string " : "";
  fail("expected " + what + ", got " + quoted + describe(node_));
}

std::string Value::scalar_for_number(const std::string& what) const {
  // a quoted "5" is a string in YAML; accepting it would hide a typo elsewhere
  if (!node_.IsScalar() || is_quoted(node_)) expected(what);
  std::string text = node_.Scalar();
  if (!text.empty() && text.front() == '+') text.erase(0, 1);
  return text;
}

double Value::number_as(const std::string& what) const {
  const std::string text = scalar_for_number(what);
  double value = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value)) expected(what);
  return value;
}

double Value::number() const { return number_as("a number"); }

double Value::number(const Range& range) const {
  const std::string bounds = range.text();
  std::string what = bounds.empty() ? "a number" : "a number " + bounds;
  const double value = number_as(what);
  if (!range.contains(value)) {
    if (!range.reason.empty()) what += " (" + std::string(range.reason) + ")";
    expected(what);
  }
  return value;
}

std::int64_t Value::integer(const Range& range) const {
  const double lowest = static_cast<double>(std::numeric_limits<std::int64_t>::min());
  const double highest = static_cast<double>(std::numeric_limits<std::int64_t>::max());
  double lower = std::isfinite(range.lower) ? std::ceil(range.lower) : lowest;
  double upper = std::isfinite(range.upper) ? std::floor(range.upper) : highest;
  if (range.lower_open && lower == range.lower) lower += 1.0;
  if (range.upper_open && upper == range.upper) upper -= 1.0;
  const std::int64_t low = static_cast<std::int64_t>(std::max(lower, lowest));
  const std::int64_t high = static_cast<std::int64_t>(std::min(upper, highest));
  return integer(low, high, range.reason);
}

std::int64_t Value::integer(std::int64_t lower, std::int64_t upper, std::string_view reason) const {
  std::string what = "an integer in [" + std::to_string(lower) + ", " + std::to_string(upper) + "]";
  const std::string text = scalar_for_number(what);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) expected(what);
  if (value < lower || value > upper) {
    if (!reason.empty()) what += " (" + std::string(reason) + ")";
    expected(what);
  }
  return value;
}

std::uint64_t Value::unsigned64() const {
  const std::string what = "a non-negative integer";
  const std::string text = scalar_for_number(what);
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) expected(what);
  return value;
}

bool Value::boolean() const {
  if (node_.IsScalar() && !is_quoted(node_)) {
    const std::string& text = node_.Scalar();
    if (text == "true" || text == "True" || text == "TRUE") return true;
    if (text == "false" || text == "False" || text == "FALSE") return false;
  }
  expected("true or false");
}

std::string Value::text() const {
  if (!node_.IsScalar() || node_.Scalar().empty()) expected("a non-empty string");
  return node_.Scalar();
}

std::vector<Value> Value::items() const {
  if (!node_.IsSequence()) expected("a list");
  std::vector<Value> out;
  out.reserve(node_.size());
  std::size_t index = 0;
  for (const YAML::Node& item : node_) {
    // a null item carries no mark of its own; the list's line is the best we have
    const int item_line = item.IsNull() ? line_ : line_of(item);
    out.emplace_back(file_, item, key_ + "[" + std::to_string(index) + "]", item_line);
    ++index;
  }
  return out;
}

Map Value::map(std::vector<std::string_view> allowed) const { return Map(*this, std::move(allowed)); }

Map::Map(const Value& self, std::vector<std::string_view> allowed) : self_(self) {
  if (!self.node().IsMap()) self.expected("a map with keys " + list_keys(allowed));
  for (const auto& entry : self.node()) {
    const int key_line = line_of(entry.first);
    if (!entry.first.IsScalar()) {
      throw ConfigError(self.file(), key_line, self.key(), "expected a plain key, got " + describe(entry.first));
    }
    const std::string name = entry.first.Scalar();
    const std::string path = join(self.key(), name);
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      std::string message = "unknown key";
      std::string_view closest;
      std::size_t closest_edits = kMaxSuggestionEdits + 1;
      // a key written without its unit suffix ("yaw" for "yaw_deg") is the likeliest slip
      for (const auto candidate : allowed) {
        if (candidate.starts_with(name + "_")) {
          closest = candidate;
          closest_edits = 0;
          break;
        }
      }
      for (const auto candidate : allowed) {
        const std::size_t edits = edit_distance(name, candidate);
        if (edits < closest_edits && edits < std::max(name.size(), candidate.size())) {
          closest = candidate;
          closest_edits = edits;
        }
      }
      if (!closest.empty()) message += " (did you mean '" + std::string(closest) + "'?)";
      throw ConfigError(self.file(), key_line, path, message + "; valid keys here: " + list_keys(allowed));
    }
    for (const auto& seen : entries_) {
      if (seen.first == name) {
        throw ConfigError(self.file(), key_line, path,
                          "duplicate key (first given at line " + std::to_string(seen.second.line()) + ")");
      }
    }
    // a null value has no mark of its own; point at its key
    const int value_line = entry.second.IsNull() ? key_line : line_of(entry.second);
    entries_.emplace_back(name, Value(self.file_, entry.second, path, value_line));
  }
}

std::optional<Value> Map::get(std::string_view key) const {
  for (const auto& entry : entries_) {
    if (entry.first == key) return entry.second;
  }
  return std::nullopt;
}

Value Map::require(std::string_view key) const {
  if (auto value = get(key)) return *value;
  throw ConfigError(self_.file(), self_.line(), join(self_.key(), key), "missing required key");
}

void Map::fail(const Problem& problem) const {
  // the problem's key is "<this map's key>.<name>[...]": report it at <name>'s line if it is here
  std::string_view rest(problem.key);
  if (!self_.key().empty() && rest.starts_with(self_.key())) rest.remove_prefix(self_.key().size());
  if (rest.starts_with('.')) rest.remove_prefix(1);
  const std::string_view name = rest.substr(0, rest.find_first_of(".["));
  where(name).fail(problem);
}

Value parse_document(const std::string& text, const std::string& label) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::ParserException& error) {
    throw ConfigError(label, error.mark.is_null() ? 0 : error.mark.line + 1, "", "YAML syntax error: " + error.msg);
  }
  if (documents.size() > 1) {
    throw ConfigError(label, line_of(documents[1]), "",
                      "a second YAML document (after '---') is not accepted: one file holds one configuration");
  }
  return adopt_document(documents.empty() ? YAML::Node() : documents.front(), label);
}

Value adopt_document(const YAML::Node& root, const std::string& label) {
  refuse_tags(root, label);
  const int root_line = root.IsDefined() && !root.IsNull() ? line_of(root) : 0;
  return Value(std::make_shared<const std::string>(label), root, "", root_line);
}

Value load_document(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path.string(), 0, "", "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path.string(), 0, "", "cannot read the file");
  return parse_document(text.str(), path.string());
}

}  // namespace picket::config
