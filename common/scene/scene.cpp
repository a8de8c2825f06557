#include "common/scene/scene.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/error/error.hpp"
#include "common/scene/schema.hpp"
#include "common/scene/validate.hpp"

namespace dfb::scene {

struct SceneData {
  std::string file, text;
  YAML::Node root;
};

Scene Scene::from_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw SceneError(fmt::format("{}: cannot open the scene file", file));
  std::stringstream buffer;
  buffer << in.rdbuf();
  return from_text(buffer.str(), file);
}

Scene Scene::from_text(const std::string& text, const std::string& file) {
  auto data = std::make_shared<SceneData>();
  data->file = file;
  data->text = text;
  try {
    data->root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw SceneError(fmt::format("{}:{}:{}: YAML syntax error: {}", file, e.mark.line + 1,
                                 e.mark.column + 1, e.msg));
  }
  std::vector<std::string> problems;
  try {
    problems = validate(scene_schema(), data->root, file);
  } catch (const YAML::Exception& e) {  // a construct the walker did not foresee
    throw SceneError(fmt::format("{}:{}:{}: cannot read the scene: {}", file, e.mark.line + 1,
                                 e.mark.column + 1, e.msg));
  }
  if (!problems.empty()) {
    std::string message = fmt::format("{}: {} problem{} in the scene:", file, problems.size(),
                                      problems.size() == 1 ? "" : "s");
    for (const auto& p : problems) message += "\n  " + p;
    throw SceneError(message);
  }
  return Scene(std::move(data));
}

std::array<double, 3> gravity_vector(const Node& root) {
  const Node g = root.section("gravity");
  const double a = g.number("slope_deg") * M_PI / 180, m = g.number("magnitude");
  return {m * std::sin(a), 0.0, -m * std::cos(a)};
}

std::optional<double> retention_x(const Node& root) {
  if (!root.has("barrier")) return std::nullopt;
  const Node b = root.section("barrier");
  if (!b.has("retention_x") && b.section("mesh").string("type") == "half_disc")
    return b.section("mesh").vec3("center")[0];
  return b.number("retention_x");
}

Node Scene::root() const {
  return Node(data_, std::make_shared<const YAML::Node>(data_->root), "", "");
}
const std::string& Scene::file() const {
  return data_->file;
}
const std::string& Scene::text() const {
  return data_->text;
}

Node::Node(std::shared_ptr<const SceneData> data, std::shared_ptr<const YAML::Node> yaml,
           std::string path, std::string schema_path)
    : data_(std::move(data)),
      yaml_(std::move(yaml)),
      path_(std::move(path)),
      schema_path_(std::move(schema_path)) {}

std::string Node::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}
std::string Node::child_schema_path(const std::string& key) const {
  return schema_path_.empty() ? key : schema_path_ + "." + key;
}

namespace {

const Key& declared(const std::string& schema_path, Type type) {
  const Key* k = scene_schema().find(schema_path);
  if (!k || k->type != type)
    throw std::logic_error(fmt::format("scene key '{}' is not declared as a {} in scene_keys.cpp",
                                       schema_path, type_name(type)));
  return *k;
}

}  // namespace

bool Node::has(const std::string& key) const {
  return yaml_ && yaml_->IsMap() && (*yaml_)[key].IsDefined() && !(*yaml_)[key].IsNull();
}

std::string Node::file_path(const std::string& key) const {
  std::filesystem::path p = string(key);
  if (p.empty() || p.is_absolute()) return p.string();
  return (std::filesystem::path(data_->file).parent_path() / p).string();
}

std::string Node::where(const std::string& key) const {
  YAML::Mark mark = YAML::Mark::null_mark();
  if (yaml_) mark = (key.empty() || !has(key)) ? yaml_->Mark() : (*yaml_)[key].Mark();
  std::string path = key.empty() ? path_ : child_path(key);
  if (mark.is_null()) return fmt::format("{}: {}", data_->file, path);
  return fmt::format("{}:{}:{}: {}", data_->file, mark.line + 1, mark.column + 1, path);
}

namespace {

YAML::Node value_or_default(const Node& node, bool present, const YAML::Node& given,
                            const Key& key) {
  if (present) return given;
  if (!key.default_value)
    throw SceneError(fmt::format("{}: required key missing ({})", node.where(key.name()), key.doc));
  return YAML::Load(*key.default_value);
}

}  // namespace

YAML::Node Node::value(const std::string& key, int type) const {
  const Key& k = declared(child_schema_path(key), static_cast<Type>(type));
  return value_or_default(*this, has(key), has(key) ? (*yaml_)[key] : YAML::Node(), k);
}

double Node::number(const std::string& key) const {
  return value(key, static_cast<int>(Type::number)).as<double>();
}

std::int64_t Node::integer(const std::string& key) const {
  // Validated as a whole number, possibly written 1e3: read as a number, then convert.
  const double v = value(key, static_cast<int>(Type::integer)).as<double>();
  if (!(std::abs(v) < 9.2e18)) throw SceneError(fmt::format("{}: {} is too large", where(key), v));
  return static_cast<std::int64_t>(v);
}

bool Node::boolean(const std::string& key) const {
  return value(key, static_cast<int>(Type::boolean)).as<bool>();
}

std::string Node::string(const std::string& key) const {
  const Key* k = scene_schema().find(child_schema_path(key));
  Type t = (k && k->type == Type::choice) ? Type::choice : Type::string;
  return value(key, static_cast<int>(t)).as<std::string>();
}

std::array<double, 3> Node::vec3(const std::string& key) const {
  YAML::Node v = value(key, static_cast<int>(Type::vec3));
  return {v[0].as<double>(), v[1].as<double>(), v[2].as<double>()};
}

Node Node::section(const std::string& key) const {
  declared(child_schema_path(key), Type::section);
  auto child = has(key) ? std::make_shared<const YAML::Node>((*yaml_)[key]) : nullptr;
  return Node(data_, child, child_path(key), child_schema_path(key));
}

std::vector<Node> Node::list(const std::string& key) const {
  declared(child_schema_path(key), Type::list);
  std::vector<Node> items;
  if (!has(key)) return items;
  const YAML::Node seq = (*yaml_)[key];
  for (std::size_t i = 0; i < seq.size(); ++i)
    items.push_back(Node(data_, std::make_shared<const YAML::Node>(seq[i]),
                         fmt::format("{}[{}]", child_path(key), i), child_schema_path(key) + "[]"));
  return items;
}

std::string Node::opaque_yaml(const std::string& key) const {
  declared(child_schema_path(key), Type::opaque);
  if (!has(key)) return {};
  YAML::Emitter out;
  out << (*yaml_)[key];
  return out.c_str();
}

}  // namespace dfb::scene
