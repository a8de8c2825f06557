// A validated scene file. Loading checks the whole file against the schema (scene_schema())
// and reports every problem at once, each with FILE:LINE:COLUMN, the key, the allowed values
// and, for a mistyped key, the nearest valid one. Access goes through Node views that return
// the file's value or the schema's default, so a default is never written at a call site.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace dfb::scene {

class Schema;
struct SceneData;

// A view of one section (or list item) of a loaded scene. Cheap to copy; valid while its
// Scene lives.
class Node {
 public:
  bool has(const std::string& key) const;  // present in the file (not just defaulted)
  double number(const std::string& key) const;
  std::int64_t integer(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::string string(const std::string& key) const;  // also for choice keys
  // A string key naming a file: relative paths are taken from the scene file's folder.
  std::string file_path(const std::string& key) const;
  std::array<double, 3> vec3(const std::string& key) const;
  Node section(const std::string& key) const;  // an absent section gives defaults
  std::vector<Node> list(const std::string& key) const;
  std::string opaque_yaml(const std::string& key) const;  // "" if absent
  // "FILE:LINE:COL: PATH" of a key (or of this node when key is empty), for error messages.
  std::string where(const std::string& key = {}) const;
  const std::string& path() const { return path_; }

 private:
  friend class Scene;
  Node(std::shared_ptr<const SceneData> data, std::shared_ptr<const YAML::Node> yaml,
       std::string path, std::string schema_path);
  std::string child_path(const std::string& key) const;
  std::string child_schema_path(const std::string& key) const;
  YAML::Node value(const std::string& key, int type) const;  // file value or schema default
  std::shared_ptr<const SceneData> data_;
  std::shared_ptr<const YAML::Node> yaml_;  // null for an absent section
  std::string path_;                        // "fluid.regions[2]"
  std::string schema_path_;                 // "fluid.regions[]"
};

// The gravity vector of a scene, in the channel frame (x downhill): g (sin a, 0, -cos a) from
// gravity.magnitude and gravity.slope_deg. The one place that rule is written.
std::array<double, 3> gravity_vector(const Node& root);

// The x of the plane across the channel upstream of which material counts as retained by the
// barrier (barrier.retention_x; for a half disc without it, the disc's plane); none without a
// barrier. The one place that rule is written (the LBM and DEM report their retained masses).
std::optional<double> retention_x(const Node& root);

class Scene {
 public:
  // Parse and validate; throws SceneError listing every problem found.
  static Scene from_file(const std::string& file);
  static Scene from_text(const std::string& yaml_text, const std::string& file_name);

  Node root() const;
  bool has_section(const std::string& section) const { return root().has(section); }
  const std::string& file() const;
  const std::string& text() const;  // the file verbatim (travels in Configure)

 private:
  explicit Scene(std::shared_ptr<const SceneData> data) : data_(std::move(data)) {}
  std::shared_ptr<const SceneData> data_;
};

}  // namespace dfb::scene
