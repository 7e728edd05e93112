// The figure catalogue's lookups (figure_catalogue.hpp): names and families, pointers matched
// against a summary's leaves. The rows themselves are in figure_catalogue.cpp.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "wallbench/driver/figure_catalogue.hpp"
#include "wallbench/driver/report.hpp"

namespace wallbench::driver {

namespace {

const char* kPlaceholders[] = {"{probe}", "{body}"};

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

// `pointer` matches `pattern` where the pattern's placeholder stands for one key of any name.
bool pointer_matches(const std::string& pattern, const std::string& pointer) {
  for (const char* p : kPlaceholders) {
    const auto at = pattern.find(p);
    if (at == std::string::npos) continue;
    const std::string head = pattern.substr(0, at), tail = pattern.substr(at + std::string(p).size());
    if (pointer.size() <= head.size() + tail.size() || pointer.compare(0, head.size(), head) != 0) return false;
    if (pointer.compare(pointer.size() - tail.size(), tail.size(), tail) != 0) return false;
    const std::string key = pointer.substr(head.size(), pointer.size() - head.size() - tail.size());
    return key.find('/') == std::string::npos;
  }
  return pattern == pointer;
}

}  // namespace

const char* Figure::family_placeholder() const {
  for (const char* p : kPlaceholders)
    if (pointer.find(p) != std::string::npos) return p;
  return nullptr;
}

std::string Figure::family_object() const {
  const char* p = family_placeholder();
  return p ? pointer.substr(0, pointer.find(p) - 1) : std::string();
}

Figure Figure::member(const std::string& key) const {
  const char* p = family_placeholder();
  if (!p) return *this;
  Figure f = *this;
  for (std::string* s : {&f.name, &f.pointer, &f.header, &f.legend, &f.paired_name, &f.paired_pointer}) *s = replace_all(*s, p, key);
  return f;
}

const Figure* find_figure(const std::string& name) {
  for (const auto& f : figure_catalogue())
    if (f.name == name) return &f;
  return nullptr;
}

Figure figure(const std::string& name) {
  if (const Figure* f = find_figure(name)) return *f;
  for (const auto& f : figure_catalogue()) {
    const char* p = f.family_placeholder();
    if (!p) continue;
    const std::string head = f.name.substr(0, f.name.find(p)), tail = f.name.substr(f.name.find(p) + std::string(p).size());
    if (name.size() > head.size() + tail.size() && name.compare(0, head.size(), head) == 0 &&
        name.compare(name.size() - tail.size(), tail.size(), tail) == 0)
      return f.member(name.substr(head.size(), name.size() - head.size() - tail.size()));
  }
  throw std::logic_error("figure catalogue: no figure named '" + name + "'");
}

double figure_value(const nlohmann::json& row, const std::string& name) {
  const auto* v = find_value(row, figure(name).pointer);
  return v && v->is_number() ? v->get<double>() : std::nan("");
}

// Consecutive rows of one family are expanded member by member (P1's figures, then P3's), so a
// table keeps each probe's or body's columns together.
std::vector<Figure> expand_families(const std::vector<Figure>& figures, const std::vector<nlohmann::json>& rows) {
  std::vector<Figure> out;
  for (std::size_t i = 0; i < figures.size();) {
    const Figure& f = figures[i];
    if (!f.family()) {
      out.push_back(f);
      ++i;
      continue;
    }
    std::size_t end = i + 1;
    while (end < figures.size() && figures[end].family() && figures[end].family_object() == f.family_object()) ++end;
    std::vector<std::string> keys;  // sorted, as the summaries' objects are
    const nlohmann::json::json_pointer object(f.family_object());
    for (const auto& r : rows) {
      if (!r.is_object() || !r.contains(object) || !r.at(object).is_object()) continue;
      for (auto it = r.at(object).begin(); it != r.at(object).end(); ++it)
        if (std::find(keys.begin(), keys.end(), it.key()) == keys.end()) keys.push_back(it.key());
    }
    std::sort(keys.begin(), keys.end());
    for (const auto& k : keys)
      for (std::size_t j = i; j < end; ++j) out.push_back(figures[j].member(k));
    i = end;
  }
  return out;
}

// A paired figure (the reference beside the simulation) is named by its row.
bool names_a_figure(const std::string& pointer) {
  for (const auto& f : figure_catalogue())
    if (pointer_matches(f.pointer, pointer) || (!f.paired_pointer.empty() && pointer_matches(f.paired_pointer, pointer))) return true;
  return false;
}

namespace {

bool is_context(const std::string& pointer) {
  for (const auto& c : summary_context()) {
    if (c.pointer.back() == '/') {
      if (pointer.compare(0, c.pointer.size(), c.pointer) == 0) return true;
    } else if (pointer_matches(c.pointer, pointer)) {
      return true;
    }
  }
  return false;
}

void collect_unlisted(const nlohmann::json& j, const std::string& at, std::vector<std::string>& out) {
  if (j.is_object()) {  // an empty object has no leaves
    for (auto it = j.begin(); it != j.end(); ++it) collect_unlisted(*it, at + "/" + it.key(), out);
    return;
  }
  if (!names_a_figure(at) && !is_context(at)) out.push_back(at);
}

}  // namespace

std::vector<std::string> unlisted_leaves(const nlohmann::json& summary) {
  std::vector<std::string> out;
  collect_unlisted(summary, "", out);
  return out;
}

}  // namespace wallbench::driver
