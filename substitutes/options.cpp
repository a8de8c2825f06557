#include "substitutes/options.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "common/error/error.hpp"
#include "common/scene/schema.hpp"

namespace dfb::substitutes {

Options::Options(const std::string& yaml, std::string where,
                 const std::map<std::string, std::string>& allowed)
    : root_(std::make_unique<YAML::Node>(yaml.empty() ? YAML::Node() : YAML::Load(yaml))),
      where_(std::move(where)) {
  std::vector<std::string> names;
  std::string list;
  for (const auto& [k, doc] : allowed) {
    names.push_back(k);
    list += fmt::format("\n    {}: {}", k, doc);
  }
  if (!root_->IsMap()) return;
  for (const auto& item : *root_) {
    const std::string key = item.first.as<std::string>();
    if (allowed.count(key)) continue;
    auto guess = scene::nearest(key, names);
    throw SceneError(fmt::format("{}.{}: unknown option{}; allowed options:{}", where_, key,
                                 guess ? "; did you mean '" + *guess + "'?" : "", list));
  }
}

Options::~Options() = default;

bool Options::has(const std::string& key) const {
  return root_->IsMap() && (*root_)[key].IsDefined();
}

double Options::number(const std::string& key, double fallback) const {
  if (!has(key)) return fallback;
  try {
    return (*root_)[key].as<double>();
  } catch (const YAML::Exception&) {
    throw SceneError(fmt::format("{}.{}: expected a number, got '{}'", where_, key,
                                 (*root_)[key].as<std::string>("?")));
  }
}

double Options::required_number(const std::string& key) const {
  if (!has(key)) throw SceneError(fmt::format("{}.{}: required option missing", where_, key));
  return number(key, 0);
}

std::string Options::string(const std::string& key, const std::string& fallback) const {
  return has(key) ? (*root_)[key].as<std::string>() : fallback;
}

}  // namespace dfb::substitutes
