#include "common/scene/validate.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "common/scene/schema.hpp"

namespace dfb::scene {
namespace {

struct Walker {
  const Schema& schema;
  const std::string& file;
  std::vector<std::string> problems;

  std::string at(const YAML::Node& n, const std::string& path) const {
    const YAML::Mark m = n.Mark();
    if (m.is_null()) return fmt::format("{}: {}", file, path);
    return fmt::format("{}:{}:{}: {}", file, m.line + 1, m.column + 1, path);
  }

  static std::string join(const std::vector<std::string>& words) {
    std::string out;
    for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
    return out;
  }

  static bool as_number(const YAML::Node& n, double& out) {
    if (!n.IsScalar()) return false;
    try {
      out = n.as<double>();
      return true;
    } catch (const YAML::Exception&) {
      return false;
    }
  }

  void check_number(const YAML::Node& n, const std::string& path, const Key& k) {
    double v = 0;
    if (!as_number(n, v)) {
      problems.push_back(fmt::format("{}: expected a number{}, got '{}'", at(n, path),
                                     k.unit.empty() ? "" : " in " + k.unit, dump(n)));
      return;
    }
    if (k.type == Type::integer && v != std::floor(v)) {
      problems.push_back(fmt::format("{}: expected a whole number, got {}", at(n, path), dump(n)));
      return;
    }
    if (!k.range.contains(v))
      problems.push_back(fmt::format("{}: {} is out of range; allowed: {}{}", at(n, path), dump(n),
                                     k.range.describe(), k.unit.empty() ? "" : " " + k.unit));
  }

  static std::string dump(const YAML::Node& n) {
    if (n.IsScalar()) return n.Scalar();
    YAML::Emitter e;
    e << YAML::Flow << n;
    return e.c_str();
  }

  void check_value(const YAML::Node& n, const std::string& path, const std::string& spath,
                   const Key& k) {
    switch (k.type) {
      case Type::number:
      case Type::integer:
        check_number(n, path, k);
        break;
      case Type::boolean:
        try {
          (void)n.as<bool>();
        } catch (const YAML::Exception&) {
          problems.push_back(
              fmt::format("{}: expected true or false, got '{}'", at(n, path), dump(n)));
        }
        break;
      case Type::string:
        if (!n.IsScalar())
          problems.push_back(fmt::format("{}: expected text, got '{}'", at(n, path), dump(n)));
        break;
      case Type::choice:
        check_choice(n, path, k);
        break;
      case Type::vec3:
        check_vec3(n, path, k);
        break;
      case Type::section:
        walk_map(n, path, spath);
        break;
      case Type::list:
        check_list(n, path, spath);
        break;
      case Type::opaque:
        if (!n.IsMap())
          problems.push_back(fmt::format("{}: expected a map of options", at(n, path)));
        break;
    }
  }

  void check_choice(const YAML::Node& n, const std::string& path, const Key& k) {
    std::string v = n.IsScalar() ? n.Scalar() : dump(n);
    for (const auto& a : k.allowed)
      if (a == v) return;
    auto guess = nearest(v, k.allowed);
    problems.push_back(fmt::format("{}: '{}' is not allowed{}; allowed: {}", at(n, path), v,
                                   guess ? "; did you mean '" + *guess + "'?" : "",
                                   join(k.allowed)));
  }

  void check_vec3(const YAML::Node& n, const std::string& path, const Key& k) {
    double v = 0;
    bool ok = n.IsSequence() && n.size() == 3;
    for (std::size_t i = 0; ok && i < 3; ++i) ok = as_number(n[i], v) && std::isfinite(v);
    if (!ok)
      problems.push_back(fmt::format("{}: expected three numbers [x, y, z]{}, got '{}'",
                                     at(n, path), k.unit.empty() ? "" : " in " + k.unit, dump(n)));
  }

  void check_list(const YAML::Node& n, const std::string& path, const std::string& spath) {
    if (!n.IsSequence()) {
      problems.push_back(
          fmt::format("{}: expected a list (items starting with '- ')", at(n, path)));
      return;
    }
    for (std::size_t i = 0; i < n.size(); ++i)
      walk_map(n[i], fmt::format("{}[{}]", path, i), spath + "[]");
  }

  // Checks a map against the keys declared under schema path `spath`.
  void walk_map(const YAML::Node& n, const std::string& path, const std::string& spath) {
    if (!n.IsMap()) {
      problems.push_back(fmt::format("{}: expected a section (a map of keys), got '{}'",
                                     at(n, path.empty() ? "(top level)" : path), dump(n)));
      return;
    }
    auto children = schema.children(spath);
    std::vector<std::string> names;
    for (const Key* c : children) names.push_back(c->name());
    for (const auto& item : n) {
      if (!item.first.IsScalar()) {
        problems.push_back(fmt::format("{}: a key must be a plain name, got '{}'",
                                       at(item.first, path.empty() ? "(top level)" : path),
                                       dump(item.first)));
        continue;
      }
      const std::string name = item.first.as<std::string>();
      const std::string child = path.empty() ? name : path + "." + name;
      const std::string schild = spath.empty() ? name : spath + "." + name;
      const Key* k = schema.find(schild);
      if (!k) {
        auto guess = nearest(name, names);
        problems.push_back(
            fmt::format("{}: unknown key{}; allowed keys{}: {}", at(item.first, child),
                        guess ? "; did you mean '" + *guess + "'?" : "",
                        path.empty() ? " at the top level" : " in " + path, join(names)));
        continue;
      }
      if (item.second.IsNull() && k->type != Type::section) {
        problems.push_back(fmt::format("{}: no value given", at(item.first, child)));
        continue;
      }
      if (item.second.IsNull()) continue;  // an empty section: all defaults
      check_value(item.second, child, schild, *k);
    }
    for (const Key* c : children)
      if (c->required && !n[c->name()].IsDefined())
        problems.push_back(fmt::format(
            "{}: required {} '{}' is missing ({})", at(n, path.empty() ? "(top level)" : path),
            c->type == Type::section ? "section" : "key", c->name(), c->doc));
  }
};

}  // namespace

std::vector<std::string> validate(const Schema& schema, const YAML::Node& root,
                                  const std::string& file) {
  Walker w{schema, file, {}};
  if (!root.IsDefined() || root.IsNull()) {
    w.problems.push_back(
        fmt::format("{}: the scene is empty; it needs at least a 'run' section "
                    "with 'duration'",
                    file));
    return w.problems;
  }
  w.walk_map(root, "", "");
  return w.problems;
}

}  // namespace dfb::scene
