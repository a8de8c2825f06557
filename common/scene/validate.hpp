// Checks a parsed YAML document against a schema. Internal to common/scene.
#pragma once

#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace dfb::scene {

class Schema;

// Every problem found, each "FILE:LINE:COL: PATH: what is wrong; what is allowed".
std::vector<std::string> validate(const Schema& schema, const YAML::Node& root,
                                  const std::string& file);

}  // namespace dfb::scene
