#include "common/scene/schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dfb::scene {

const char* type_name(Type type) {
  switch (type) {
    case Type::number:
      return "number";
    case Type::integer:
      return "integer";
    case Type::boolean:
      return "boolean";
    case Type::string:
      return "string";
    case Type::choice:
      return "choice";
    case Type::vec3:
      return "vector [x, y, z]";
    case Type::section:
      return "section";
    case Type::list:
      return "list of sections";
    case Type::opaque:
      return "map (passed through)";
  }
  return "?";
}

bool Range::contains(double v) const {
  if (std::isnan(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

bool Range::bounded() const {
  return std::isfinite(lo) || std::isfinite(hi);
}

std::string Range::describe() const {
  auto num = [](double v) {
    if (std::isinf(v)) return std::string(v < 0 ? "-inf" : "inf");
    return fmt::format("{:g}", v);
  };
  return fmt::format("{}{}, {}{}", lo_open || std::isinf(lo) ? "(" : "[", num(lo), num(hi),
                     hi_open || std::isinf(hi) ? ")" : "]");
}

std::string Key::parent() const {
  auto dot = path.rfind('.');
  return dot == std::string::npos ? std::string() : path.substr(0, dot);
}

std::string Key::name() const {
  auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}

const Key& Schema::add(Key key) {
  if (find(key.path)) throw std::logic_error("scene schema: duplicate key " + key.path);
  std::string parent = key.parent();
  if (!parent.empty()) {
    bool list_item = parent.size() > 2 && parent.ends_with("[]");
    const Key* p = find(list_item ? parent.substr(0, parent.size() - 2) : parent);
    if (!p || (list_item ? p->type != Type::list : p->type != Type::section))
      throw std::logic_error("scene schema: " + key.path + " declared before its parent");
  }
  if (key.required && key.default_value)
    throw std::logic_error("scene schema: " + key.path + " is required and has a default");
  keys_.push_back(std::move(key));
  return keys_.back();
}

const Key* Schema::find(const std::string& path) const {
  for (const auto& k : keys_)
    if (k.path == path) return &k;
  return nullptr;
}

std::vector<const Key*> Schema::children(const std::string& parent) const {
  std::vector<const Key*> out;
  for (const auto& k : keys_)
    if (k.parent() == parent) out.push_back(&k);
  return out;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::optional<std::string> nearest(const std::string& word, const std::vector<std::string>& pool) {
  std::optional<std::string> best;
  std::size_t best_d = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& candidate : pool) {
    std::size_t d = edit_distance(word, candidate);
    if (d < best_d) best_d = d, best = candidate;
  }
  return best;
}

}  // namespace dfb::scene
