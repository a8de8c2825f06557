// Reading a program's own options (solvers.<role>.options in the scene): a YAML map that the
// scene schema passes through, checked here against the keys the program declares, with the
// same kind of message as the scene schema (file, key, allowed keys).
#pragma once

#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace dfb::substitutes {

class Options {
 public:
  // `yaml` is the options map as text; `where` names it in messages ("scene.yaml:
  // solvers.dem.options"); `allowed` lists every key with a one-line description.
  Options(const std::string& yaml, std::string where,
          const std::map<std::string, std::string>& allowed);
  ~Options();
  bool has(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  double required_number(const std::string& key) const;
  std::string string(const std::string& key, const std::string& fallback) const;

 private:
  std::unique_ptr<YAML::Node> root_;
  std::string where_;
};

}  // namespace dfb::substitutes
