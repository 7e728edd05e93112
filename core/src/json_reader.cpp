#include "wallbench/json_reader.hpp"

#include <algorithm>
#include <cmath>

namespace wallbench {
namespace {
// A value as the message shows it: a pasted megabyte string must not become a megabyte message.
std::string clipped(const std::string& s) {
  if (s.size() <= 60) return s;
  std::size_t cut = 57;
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
  return s.substr(0, cut) + "...";
}

std::string shown(const nlohmann::json& v) { return clipped(v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)); }

std::string describe_type(const nlohmann::json& v) {
  if (v.is_number()) return "a number (" + shown(v) + ")";
  if (v.is_string()) return "a string (" + shown(v) + ")";
  if (v.is_boolean()) return "a boolean";
  if (v.is_null()) return "null";
  return std::string("an ") + v.type_name();
}
}  // namespace

JsonReader::JsonReader(const nlohmann::json& object, std::string where) : object_(object), where_(std::move(where)) {
  if (!object_.is_object() && !object_.is_null())
    throw InputError(where_, "must be a JSON object, got " + describe_type(object_), "write { \"key\": value, ... }");
}

const nlohmann::json* JsonReader::find(const std::string& key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
  if (object_.is_null() || !object_.contains(key)) return nullptr;
  return &object_.at(key);
}

double JsonReader::number(const std::string& key, double default_value) {
  const auto* v = find(key);
  double out = default_value;
  if (v) {
    if (!v->is_number())
      throw InputError(path(key), "must be a number, got " + describe_type(*v),
                       "write a number, e.g. " + nlohmann::json(default_value).dump());
    out = v->get<double>();
    if (!std::isfinite(out)) throw InputError(path(key), "must be finite", "write a finite number");
  }
  resolved_[key] = out;
  return out;
}

double JsonReader::required_number(const std::string& key) {
  if (!object_.is_null() && !object_.contains(key)) {
    find(key);
    throw InputError(path(key), "is required but missing", "add \"" + key + "\": <number>");
  }
  return number(key, 0.0);
}

double JsonReader::positive(const std::string& key, double default_value) {
  const double v = number(key, default_value);
  if (!(v > 0.0)) throw InputError(path(key), "must be positive, got " + nlohmann::json(v).dump(), "give a value > 0");
  return v;
}

double JsonReader::in_range(const std::string& key, double default_value, double lo, double hi, const std::string& unit,
                            const std::string& fix) {
  const double v = number(key, default_value);
  if (!(v >= lo && v <= hi))
    throw InputError(path(key),
                     "must lie in [" + nlohmann::json(lo).dump() + ", " + nlohmann::json(hi).dump() + "]" +
                         (unit.empty() ? "" : " " + unit) + ", got " + nlohmann::json(v).dump(),
                     fix);
  return v;
}

double JsonReader::required_positive(const std::string& key) {
  const double v = required_number(key);
  if (!(v > 0.0)) throw InputError(path(key), "must be positive, got " + nlohmann::json(v).dump(), "give a value > 0");
  return v;
}

int JsonReader::integer(const std::string& key, int default_value) {
  const double v = number(key, default_value);
  if (std::floor(v) != v) throw InputError(path(key), "must be an integer, got " + nlohmann::json(v).dump(), "give a whole number");
  // Beyond int the cast below is undefined (1e300 became INT_MIN, a negative count).
  if (!(std::abs(v) <= 2147483647.0))
    throw InputError(path(key), "must be an integer of at most 2147483647 in size, got " + nlohmann::json(v).dump(),
                     "give a whole number of ordinary size");
  resolved_[key] = static_cast<int>(v);
  return static_cast<int>(v);
}

bool JsonReader::boolean(const std::string& key, bool default_value) {
  const auto* v = find(key);
  bool out = default_value;
  if (v) {
    if (!v->is_boolean()) throw InputError(path(key), "must be true or false, got " + describe_type(*v), "write true or false");
    out = v->get<bool>();
  }
  resolved_[key] = out;
  return out;
}

std::string JsonReader::text(const std::string& key, const std::string& default_value) {
  const auto* v = find(key);
  std::string out = default_value;
  if (v) {
    if (!v->is_string()) throw InputError(path(key), "must be a string, got " + describe_type(*v), "write a quoted string");
    out = v->get<std::string>();
  }
  resolved_[key] = out;
  return out;
}

std::string JsonReader::choice(const std::string& key, const std::string& default_value, const std::vector<std::string>& choices) {
  const std::string v = text(key, default_value);
  std::string all;
  for (const auto& c : choices) {
    if (c == v) return v;
    all += (all.empty() ? "" : ", ") + c;
  }
  throw InputError(path(key), "'" + v + "' is not one of the choices", "use one of: " + all);
}

std::vector<double> JsonReader::numbers(const std::string& key, std::size_t count, const std::vector<double>& default_value) {
  const auto* v = find(key);
  std::vector<double> out = default_value;
  if (v) {
    const std::string fix = "write an array of " + std::to_string(count) + " numbers, e.g. [0.0, 1.0]";
    if (!v->is_array() || (count && v->size() != count))
      throw InputError(path(key), "must be an array of " + std::to_string(count) + " numbers, got " + describe_type(*v), fix);
    out.clear();
    for (std::size_t i = 0; i < v->size(); ++i) {
      if (!(*v)[i].is_number())
        throw InputError(path(key) + "/" + std::to_string(i), "must be a number, got " + describe_type((*v)[i]), fix);
      out.push_back((*v)[i].get<double>());
      // as number() does: a scenario built in code (or a future parser) can hold inf or NaN
      if (!std::isfinite(out.back())) throw InputError(path(key) + "/" + std::to_string(i), "must be finite", fix);
    }
  }
  resolved_[key] = out;
  return out;
}

const nlohmann::json& JsonReader::raw(const std::string& key) {
  static const nlohmann::json null_value;
  const auto* v = find(key);
  if (v) resolved_[key] = *v;
  return v ? *v : null_value;
}

void JsonReader::finish() {
  if (object_.is_null()) return;
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (std::find(known_.begin(), known_.end(), it.key()) != known_.end()) continue;
    std::string all;
    for (const auto& k : known_) all += (all.empty() ? "" : ", ") + k;
    // The key as JSON text and the path escaped (RFC 6901): a key with '/' or a line break in it
    // must still give one line that points at it.
    std::string escaped;
    for (char c : it.key()) escaped += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
    std::string segment = nlohmann::json(escaped).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    segment = segment.substr(1, segment.size() - 2);  // the quotes off, control characters still escaped
    segment = clipped(segment);
    throw InputError(where_ + "/" + segment, "unknown key " + shown(nlohmann::json(it.key())), "known keys here: " + all);
  }
}

}  // namespace wallbench
