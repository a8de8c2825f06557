// Unit tests of scene validation; they assert on the message text users see.
#include "common/scene/scene.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "common/error/error.hpp"
#include "common/scene/reference.hpp"
#include "common/scene/schema.hpp"

namespace {
using namespace dfb;
using ::testing::HasSubstr;

std::string problems(const std::string& yaml) {
  try {
    scene::Scene::from_text(yaml, "s.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(Scene, MinimalSceneGetsDefaults) {
  auto s = scene::Scene::from_text("run: {duration: 2}\ngrains: {}\n", "s.yaml");
  auto root = s.root();
  EXPECT_DOUBLE_EQ(root.section("run").number("duration"), 2.0);
  EXPECT_EQ(root.section("run").string("name"), "run");
  EXPECT_DOUBLE_EQ(root.section("grains").number("density"), 3500.0);
  EXPECT_DOUBLE_EQ(root.section("gravity").number("magnitude"), 9.81);  // absent section
  EXPECT_EQ(root.section("coupling").string("schedule"), "sequential");
  EXPECT_TRUE(s.has_section("grains"));
  EXPECT_FALSE(s.has_section("fluid"));
}

TEST(Scene, UnknownKeySuggestsNearestWithFileLine) {
  std::string msg = problems("run:\n  duration: 1\ngrains:\n  densty: 3000\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:4:3: grains.densty: unknown key; did you mean 'density'?"));
  EXPECT_THAT(msg, HasSubstr("allowed keys in grains: density, young_modulus"));
}

TEST(Scene, OutOfRangeNamesRangeAndUnit) {
  std::string msg = problems("run: {duration: 1}\nfluid:\n  lattice_spacing: 0.1\n  density: -5\n");
  EXPECT_THAT(msg, HasSubstr("s.yaml:4:12: fluid.density: -5 is out of range; allowed: (0, inf) "
                             "kg/m^3"));
}

TEST(Scene, WrongTypeIsNamed) {
  EXPECT_THAT(problems("run: {duration: soon}\n"),
              HasSubstr("s.yaml:1:17: run.duration: expected a number in s, got 'soon'"));
  EXPECT_THAT(problems("run: {duration: 1}\ngrains:\n  list:\n    - {id: 1, radius: 0.1, "
                       "position: [1, 2]}\n"),
              HasSubstr("grains.list[0].position: expected three numbers [x, y, z] in m"));
}

TEST(Scene, ChoiceListsAllowedValues) {
  EXPECT_THAT(problems("run: {duration: 1}\ncoupling: {schedule: sequental}\n"),
              HasSubstr("coupling.schedule: 'sequental' is not allowed; did you mean "
                        "'sequential'?; allowed: sequential, concurrent"));
}

TEST(Scene, MissingRequiredKeysAndSections) {
  EXPECT_THAT(problems("grains: {}\n"), HasSubstr("required section 'run' is missing"));
  EXPECT_THAT(problems("run: {name: x}\n"),
              HasSubstr("s.yaml:1:6: run: required key 'duration' is missing (Simulated time "
                        "span.)"));
  EXPECT_THAT(problems("run: {duration: 1}\nfluid: {density: 1000}\n"),
              HasSubstr("fluid: required key 'lattice_spacing' is missing"));
}

TEST(Scene, ReportsEveryProblemAtOnce) {
  std::string msg = problems("run: {duration: -1, nme: x}\ngrains: {densty: 1}\n");
  EXPECT_THAT(msg, HasSubstr("3 problems in the scene"));
}

TEST(Scene, YamlSyntaxErrorHasLine) {
  EXPECT_THAT(problems("run:\n  duration: [1\n"), HasSubstr("s.yaml:3:1: YAML syntax error"));
}

TEST(Scene, ListItemsAndWhere) {
  auto s = scene::Scene::from_text(
      "run: {duration: 1}\ngrains:\n  list:\n    - {id: 7, radius: 0.2, position: [1, 2, 3]}\n",
      "s.yaml");
  auto items = s.root().section("grains").list("list");
  ASSERT_EQ(items.size(), 1u);
  EXPECT_EQ(items[0].integer("id"), 7);
  EXPECT_EQ(items[0].vec3("velocity"), (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(items[0].where("radius"), "s.yaml:4:23: grains.list[0].radius");
}

TEST(Scene, UndeclaredKeyIsAProgrammingError) {
  auto s = scene::Scene::from_text("run: {duration: 1}\n", "s.yaml");
  EXPECT_THROW(s.root().section("run").number("durration"), std::logic_error);
}

TEST(Schema, EditDistance) {
  EXPECT_EQ(scene::edit_distance("densty", "density"), 1u);
  EXPECT_EQ(scene::edit_distance("", "abc"), 3u);
  EXPECT_FALSE(scene::nearest("zzzzzz", {"density", "radius"}).has_value());
}

// docs/scene-reference.md is generated from the schema; this keeps the docs true to the code.
TEST(Schema, ReferenceDocMatchesTheCode) {
  std::ifstream in(std::string(DFB_SOURCE_DIR) + "/docs/scene-reference.md");
  ASSERT_TRUE(in) << "docs/scene-reference.md missing: run `orchestrator schema > "
                     "docs/scene-reference.md`";
  std::string doc((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(doc, scene::reference_markdown(scene::scene_schema()))
      << "docs/scene-reference.md is stale: run `orchestrator schema > docs/scene-reference.md`";
}

}  // namespace
