// Integration tests of the substitutes, over the real protocol, and of the command line that
// every program shares.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "tests/integration/harness.hpp"

namespace {
using namespace dfb::testing;
using ::testing::HasSubstr;

// A grain of radius r moving at v into a fixed point from first touch at t = 0 overlaps by
// xi = v t and pushes the point with the paper's Hertz force F = K sqrt(r) xi^1.5, K = (2/3) E /
// (1 - nu^2); the impulse up to T is K sqrt(r) v^1.5 T^2.5 / 2.5. prescribed_grains integrates it
// with the midpoint rule in steps dt: relative error about (5/32)(dt/T)^2 = 2e-4 here, so 1e-3.
TEST(Substitutes, RigidBarrierReceivesTheHertzImpulse) {
  std::string out = fresh_dir("single");
  ASSERT_EQ(orchestrate(scene_path("substitutes_single_contact.yaml"), out), 0)
      << read_file(out + ".log");
  auto r = report(out);
  const double T = r["plan"]["windows"].get<double>() * r["plan"]["window_dt"].get<double>();
  const double K = 2.0 / 3.0 * 1e9 / (1 - 0.3 * 0.3), radius = 0.2, v = 1.0;
  const double exact = K * std::sqrt(radius) * std::pow(v, 1.5) * std::pow(T, 2.5) / 2.5;
  const double got = r["final_figures"]["shell.impulse_x"].get<double>();
  EXPECT_NEAR(got / exact, 1.0, 1e-3) << "impulse " << got << " vs " << exact;
  EXPECT_EQ(r["final_figures"]["shell.nodes"].get<double>(), 1.0);
  EXPECT_EQ(r["final_figures"]["shell.loaded_nodes"].get<double>(), 1.0);
  // The time step the DEM role chose, and why, is in the report.
  for (const auto& s : r["solvers"]) {
    if (s["role"] == "dem") {
      EXPECT_EQ(s["time_step"]["criterion"], "Hertz contact time at grains.impact_speed / 20");
    }
  }
  std::printf("impulse %.6g N s, closed form %.6g N s, relative error %.2e\n", got, exact,
              got / exact - 1);
}

// The rigid substitute reads a Gmsh barrier as shell_solver does (it used to read every
// non-half-disc mesh as OBJ): the plate's 81 nodes, from .msh as from .obj.
TEST(Substitutes, RigidBarrierReadsGmshAndObjMeshes) {
  for (const std::string mesh : {"{type: obj, file: shell_driver_plate_8x8.obj}",
                                 "{type: gmsh, file: shell_driver_plate_8x8.msh}"}) {
    std::string dir = fresh_dir("rigid-mesh");
    std::string scene = scene_variant("substitutes_single_contact.yaml", dir + "/s.yaml",
                                      {{"{type: obj, file: single_vertex.obj}", mesh}});
    // The copy lives in a fresh folder: point the mesh file at the test scenes' folder.
    std::string text = read_file(scene);
    const auto at = text.find("file: ") + 6;
    text.insert(at, std::string(DFB_SCENES_DIR) + "/");
    std::ofstream(scene) << text;
    ASSERT_EQ(run({bin("rigid_barrier"), "run", scene, "--out", dir + "/out"}, dir + "/log"), 0)
        << read_file(dir + "/log");
    EXPECT_THAT(read_file(dir + "/log"), HasSubstr("81 contact points")) << mesh;
  }
}

TEST(Substitutes, StandaloneRunOfOneProgram) {
  std::string out = fresh_dir("standalone");
  ASSERT_EQ(run({bin("rigid_barrier"), "run", scene_path("substitutes_single_contact.yaml"),
                 "--out", out},
                out + ".log"),
            0)
      << read_file(out + ".log");
  auto r = report(out);
  EXPECT_EQ(r["mode"], "standalone");
  EXPECT_EQ(r["program"], "rigid_barrier");
  EXPECT_TRUE(std::filesystem::exists(out + "/series.h5"));
}

TEST(Substitutes, EveryProgramHasHelp) {
  for (const char* p : {"orchestrator", "lbm_solver", "dem_solver", "shell_solver", "rigid_barrier",
                        "prescribed_grains", "coupled_mass"}) {
    std::string log = fresh_dir("help") + "/log";
    EXPECT_EQ(run({bin(p), "--help"}, log), 0) << p;
    EXPECT_THAT(read_file(log), HasSubstr("Usage:")) << p;
  }
}

// A real solver given a scene it cannot run (here: a fluid section without any fluid) refuses
// it, and the run's status names the file, the key and what is wrong.
TEST(Substitutes, SolverRefusesASceneItCannotRunClearly) {
  std::string dir = fresh_dir("refuse");
  std::string scene = scene_variant(
      "two_masses_lbm_dem.yaml", dir + "/s.yaml",
      {{"  lbm:\n    command: coupled_mass\n    options: {mass: 2.0, position: 1.2, velocity: 0.5, "
        "stiffness: 40.0, rest_length: 1.0, dt: 1.0e-3}",
        "  lbm:\n    command: lbm_solver"}});
  EXPECT_EQ(orchestrate(scene, dir + "/out"), 1);
  EXPECT_THAT(report(dir + "/out")["status"].get<std::string>(),
              HasSubstr("s.yaml:7:3: fluid.regions: no fluid region given; list at least one"));
}

// The shell solver reads OBJ barriers too, and refuses one that cannot carry a shell (a single
// vertex, no triangles), naming the key and the file.
TEST(Substitutes, ShellSolverRefusesAnObjBarrierWithoutTriangles) {
  std::string dir = fresh_dir("shell-obj");
  std::string scene =
      scene_variant("substitutes_single_contact.yaml", dir + "/s.yaml",
                    {{"shell: {command: rigid_barrier}", "shell: {command: shell_solver}"},
                     {"file: single_vertex.obj", "file: " + scene_path("single_vertex.obj")}});
  EXPECT_EQ(orchestrate(scene, dir + "/out"), 1);
  EXPECT_THAT(report(dir + "/out")["status"].get<std::string>(),
              HasSubstr("barrier.mesh.file: " + scene_path("single_vertex.obj") +
                        ": the mesh has no triangles"));
}

TEST(Scenes, CheckListsTheSolversAScenesNeeds) {
  std::string log = fresh_dir("check") + "/log";
  EXPECT_EQ(run({bin("orchestrator"), "check", scene_path("two_masses_lbm_dem.yaml")}, log), 0);
  EXPECT_THAT(read_file(log), HasSubstr("valid; solvers: lbm dem; couplings: lbm-dem"));
}

// Every scene shipped in scenes/ runs: its first 0.1 s of simulated time (--duration), which
// builds every model, starts every solver the scene needs and couples them for many windows.
TEST(Scenes, EveryShippedSceneRuns) {
  for (const auto& entry : std::filesystem::directory_iterator(DFB_SHIPPED_SCENES_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    std::string out = fresh_dir("scene-" + entry.path().stem().string());
    EXPECT_EQ(run({bin("orchestrator"), "run", entry.path().string(), "--out", out, "--quiet",
                   "--duration", "0.1"},
                  out + ".log"),
              0)
        << entry.path() << "\n"
        << read_file(out + ".log");
    const auto r = report(out);
    const double window = r["plan"]["window_dt"].get<double>();
    const double t = r["windows_done"].get<double>() * window;
    EXPECT_GE(t, 0.1 * (1 - 1e-9)) << entry.path();  // whole windows covering --duration
    EXPECT_LT(t, 0.1 + window) << entry.path();
  }
}

}  // namespace
