#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sph/scene_node.hpp"
#include "sph/scene_overrides.hpp"

namespace sph {
namespace {

template <class F>
SceneError scene_error(F&& f) {
  try {
    f();
  } catch (const SceneError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a SceneError";
  return SceneError("", 0, 0, "", "no error thrown");
}

constexpr const char* kScene = R"(solver:
  cfl: 0.2
  kernel: wendland_c2
fluids:
  - name: water
    density: 1000
    shape: {box: {lower: [0, 0], upper: [1, 1]}}
  - name: oil
    density: 800
)";

SceneDocument with(const std::vector<std::string>& overrides) {
  return SceneDocument::from_string(kScene, "s.yaml", overrides);
}

TEST(SceneOverrides, SetsNestedValues) {
  const SceneDocument d = with({"solver.cfl=0.3", "solver.kernel=cubic_spline"});
  EXPECT_DOUBLE_EQ(d.root().child("solver").get<double>("cfl"), 0.3);
  EXPECT_EQ(d.root().child("solver").get<std::string>("kernel"), "cubic_spline");
}

TEST(SceneOverrides, BothIndexForms) {
  const SceneDocument d = with({"fluids[0].density=998", "fluids.1.density=1e3"});
  const std::vector<SceneNode> fluids = d.root().child("fluids").items();
  EXPECT_DOUBLE_EQ(fluids[0].get<double>("density"), 998.0);
  EXPECT_DOUBLE_EQ(fluids[1].get<double>("density"), 1000.0);
  EXPECT_EQ(fluids[1].get<std::string>("name"), "oil");  // siblings untouched
}

TEST(SceneOverrides, ValuesAreYaml) {
  const SceneDocument d =
      with({"gravity=[0, -9.81]", "output.vtk=true", "fluids[1].name='light oil'"});
  EXPECT_EQ(d.root().get_vec<2>("gravity"), Vec2(0.0, -9.81));
  EXPECT_TRUE(d.root().child("output").get<bool>("vtk"));
  EXPECT_EQ(d.root().child("fluids").items()[1].get<std::string>("name"), "light oil");
}

TEST(SceneOverrides, CreatesMissingMapsAndConsumptionFlagsMisspellings) {
  const SceneDocument d = with({"solver.probes.every=10", "solver.cfll=0.1"});
  EXPECT_EQ(d.root().child("solver").child("probes").get<int>("every"), 10);
  const SceneNode solver = d.root().child("solver");
  solver.get<double>("cfl");
  solver.get<std::string>("kernel");
  for (const SceneNode& f : d.root().child("fluids").items()) {
    f.get<std::string>("name");
    f.get<double>("density");
    if (const auto shape = f.optional_child("shape")) shape->accept_subtree();
  }
  const SceneError e = scene_error([&] { d.check_all_consumed(); });
  EXPECT_STREQ(e.what(),
               "--set solver.cfll=0.1: solver.cfll: unknown key 'cfll' (known here: cfl, kernel, "
               "probes); did you mean 'cfl'?");
}

TEST(SceneOverrides, ChangesTheTypeOfAValue) {
  const SceneDocument d = with({"fluids[0].shape={polygon: [[0, 0], [1, 0], [0, 1]]}"});
  const SceneNode shape = d.root().child("fluids").items()[0].child("shape");
  EXPECT_EQ(shape.keys(), std::vector<std::string>{"polygon"});
  EXPECT_EQ(shape.child("polygon").items().size(), 3u);
}

TEST(SceneOverrides, ErrorsOnOverriddenValuesPointAtTheSetText) {
  const SceneDocument d =
      with({"fluids[0].density=-3", "fluids[1].shape={box: {lower: [0], upper: [1, 1]}}"});
  const std::vector<SceneNode> fluids = d.root().child("fluids").items();
  EXPECT_STREQ(scene_error([&] { fluids[0].get_positive("density"); }).what(),
               "--set fluids[0].density=-3: fluids[0].density: expected a positive number, got -3");
  const SceneError nested =
      scene_error([&] { fluids[1].child("shape").child("box").get_vec<2>("lower"); });
  EXPECT_EQ(nested.override_assignment(), "fluids[1].shape={box: {lower: [0], upper: [1, 1]}}");
  EXPECT_EQ(nested.key_path(), "fluids[1].shape.box.lower");
  // Values from the file keep their file positions.
  EXPECT_STREQ(scene_error([&] { fluids[0].get<int>("name"); }).what(),
               "s.yaml:5:11: fluids[0].name: expected an integer, got 'water'");
}

TEST(SceneOverrides, LaterOverrideOfParentReplacesEarlierOrigin) {
  OverrideOrigins origins;
  origins.record("a.b", "a.b=1");
  origins.record("a", "a={c: 2}");
  ASSERT_NE(origins.find("a.b"), nullptr);
  EXPECT_EQ(*origins.find("a.b"), "a={c: 2}");
  EXPECT_EQ(*origins.find("a[3].x"), "a={c: 2}");
  EXPECT_EQ(origins.find("ab"), nullptr);
  EXPECT_EQ(origins.find(""), nullptr);
}

TEST(SceneOverrides, BadFormsAreErrorsAtTheSetText) {
  const auto message = [](const std::string& assignment) {
    return std::string(scene_error([&] { with({assignment}); }).what());
  };
  EXPECT_EQ(message("solver.cfl"),
            "--set solver.cfl: expected KEY.PATH=VALUE, e.g. --set fluids[0].density=1000");
  EXPECT_EQ(message("=3"), "--set =3: empty key before '='");
  EXPECT_EQ(message("solver..cfl=3"), "--set solver..cfl=3: empty key segment in 'solver..cfl'");
  EXPECT_EQ(message("solver.=3"), "--set solver.=3: empty key segment in 'solver.'");
  EXPECT_EQ(message("fluids[2].density=1"),
            "--set fluids[2].density=1: fluids[2]: index 2 is past the end of 'fluids' (2 items)");
  EXPECT_EQ(message("fluids.7=1"),
            "--set fluids.7=1: fluids[7]: index 7 is past the end of 'fluids' (2 items)");
  EXPECT_EQ(message("solver.cfl.value=1"),
            "--set solver.cfl.value=1: solver.cfl: cannot set 'value' inside 'solver.cfl': it is "
            "the single value '0.2', not a map");
  EXPECT_EQ(message("solver[0]=1"),
            "--set solver[0]=1: solver: cannot index [0]: 'solver' is a map, not a list");
  EXPECT_EQ(message("probes[0].x=1"),
            "--set probes[0].x=1: probes: cannot index [0]: there is no list 'probes' (overrides "
            "create maps, not lists)");
  EXPECT_EQ(message("fluids.name=x"),
            "--set fluids.name=x: fluids: cannot set 'name' inside 'fluids': it is a list, not a "
            "map (index a list as fluids[0])");
  EXPECT_EQ(message("fluids[x].density=1"),
            "--set fluids[x].density=1: list index must be a non-negative integer, got '[x]' in "
            "'fluids[x].density'");
  EXPECT_NE(message("gravity=[0, 1").find("--set gravity=[0, 1: value is not valid YAML"),
            std::string::npos);
}

TEST(SceneOverrides, AppliesToARawYamlTree) {
  YAML::Node root = YAML::Load("a: {b: 1}\nlist: [1, 2]\n");
  apply_override(root, "a.b=2");
  apply_override(root, "list[1]=5");
  apply_override(root, "x.y.z=w");
  // A failing override leaves the tree as it was.
  EXPECT_THROW(apply_override(root, "new.list[0]=1"), SceneError);
  EXPECT_FALSE(root["new"].IsDefined());
  EXPECT_EQ(root["a"]["b"].as<int>(), 2);
  EXPECT_EQ(root["list"][1].as<int>(), 5);
  EXPECT_EQ(root["x"]["y"]["z"].as<std::string>(), "w");
  EXPECT_EQ(root["list"].size(), 2u);
}

TEST(SceneOverrides, NumericSegmentIsAKeyOnAMap) {
  const SceneDocument d =
      SceneDocument::from_string("levels: {0: a}\n", "s.yaml", {"levels.0=b", "levels.1=c"});
  EXPECT_EQ(d.root().child("levels").get<std::string>("0"), "b");
  EXPECT_EQ(d.root().child("levels").get<std::string>("1"), "c");
}

}  // namespace
}  // namespace sph
