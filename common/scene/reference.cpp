#include "common/scene/reference.hpp"

#include <fmt/format.h>

#include "common/scene/schema.hpp"

namespace dfb::scene {
namespace {

std::string allowed(const Key& k) {
  if (k.type == Type::choice) {
    std::string out;
    for (const auto& a : k.allowed) out += (out.empty() ? "`" : ", `") + a + "`";
    return out;
  }
  if ((k.type == Type::number || k.type == Type::integer) && k.range.bounded())
    return k.range.describe();
  return "";
}

std::string escape(std::string s) {
  std::string out;
  for (char c : s) out += (c == '|') ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

std::string reference_markdown(const Schema& schema) {
  std::string out =
      "# Scene file reference\n\n"
      "Generated from `common/scene/scene_keys.cpp` by `orchestrator schema`; do not edit by "
      "hand (a test checks that this file matches the code).\n\n"
      "A scene is one YAML file in SI units. Unknown keys are refused (with the nearest valid "
      "key suggested); every key is either required or has the default below. Leaving out an "
      "optional section switches off the process and couplings that need it. Items of a list "
      "are written `path[]`.\n";
  for (const Key& top : schema.keys()) {
    if (!top.parent().empty()) continue;
    out +=
        fmt::format("\n## `{}`{}\n\n{}\n\n", top.path, top.required ? " (required)" : "", top.doc);
    out += "| key | type | unit | default | allowed | description |\n";
    out += "|---|---|---|---|---|---|\n";
    for (const Key& k : schema.keys()) {
      if (k.path != top.path && !k.path.starts_with(top.path + ".") &&
          !k.path.starts_with(top.path + "[]"))
        continue;
      if (&k == &top) continue;
      std::string def =
          k.required ? "**required**" : (k.default_value ? "`" + *k.default_value + "`" : "");
      if (k.type == Type::section || k.type == Type::list || k.type == Type::opaque) def = "";
      out += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", k.path, type_name(k.type), k.unit,
                         def, escape(allowed(k)), escape(k.doc));
    }
  }
  return out;
}

}  // namespace dfb::scene
