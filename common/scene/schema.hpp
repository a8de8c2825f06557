// The scene schema: every key a scene file may hold, declared once (key, type, unit, default,
// allowed range or values, doc string). The same declaration validates scenes (scene.hpp),
// supplies defaults, and prints docs/scene-reference.md (reference.hpp).
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace dfb::scene {

enum class Type {
  number,   // a real number in the given unit
  integer,  // a whole number
  boolean,  // true / false
  string,   // free text (a file name, a command)
  choice,   // one of `allowed`
  vec3,     // [x, y, z], each a number in the given unit
  section,  // a map of further keys; optional sections switch parts of the run on or off
  list,     // a sequence of maps, each item with the keys declared under "path[]"
  opaque,   // a map passed through unchecked to the program that owns it (substitute options)
};

const char* type_name(Type type);

struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool contains(double v) const;
  bool bounded() const;
  std::string describe() const;  // e.g. "(0, inf)" or "[0, 90)"
};

struct Key {
  std::string path;  // "fluid.rheology.yield_stress"; list items: "fluid.regions[].min"
  Type type = Type::number;
  std::string unit;                          // SI unit, "" for dimensionless or not applicable
  std::optional<std::string> default_value;  // YAML text of the default; nullopt: see required
  bool required = false;  // must be given whenever its parent section (or list item) is present
  Range range;
  std::vector<std::string> allowed;  // for Type::choice
  std::string doc;
  std::string parent() const;  // "fluid.rheology" for "fluid.rheology.yield_stress", "" at top
  std::string name() const;    // "yield_stress"
};

class Schema {
 public:
  const Key& add(Key key);  // throws std::logic_error on a duplicate or orphan path
  const Key* find(const std::string& path) const;
  std::vector<const Key*> children(const std::string& parent) const;  // in declaration order
  const std::vector<Key>& keys() const { return keys_; }

 private:
  std::vector<Key> keys_;
};

// The schema of this project's scene files (scene_keys.cpp).
const Schema& scene_schema();

// Edit distance, used to suggest the nearest valid key for a mistyped one.
std::size_t edit_distance(const std::string& a, const std::string& b);
std::optional<std::string> nearest(const std::string& word, const std::vector<std::string>& pool);

}  // namespace dfb::scene
