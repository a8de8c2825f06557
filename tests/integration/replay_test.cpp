// Record and replay: a recorded solver re-run alone reproduces its replies bit for bit, the
// first difference is named, and a replay substitute plays a recorded solver back in a live run.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/trace/trace.hpp"
#include "messages.pb.h"
#include "tests/integration/harness.hpp"

namespace {
using namespace dfb::testing;
using ::testing::HasSubstr;

class Recorded : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir("recorded");
    scene_ = scene_variant("lifecycle_dem_shell.yaml", dir_ + "/scene.yaml",
                           {{"fault: none", "velocity: 0.0"}});
    out_ = dir_ + "/out";
    ASSERT_EQ(run({bin("orchestrator"), "run", scene_, "--out", out_, "--quiet", "--record"},
                  dir_ + "/run.log"),
              0);
  }
  std::string dir_, scene_, out_;
};

TEST_F(Recorded, TraceSizeIsReported) {
  EXPECT_GT(report(out_)["trace_bytes_per_window"].get<double>(), 100.0);
  EXPECT_THAT(read_file(out_ + "/report.txt"), HasSubstr("bytes per window"));
}

TEST_F(Recorded, SolverReplayedAloneMatchesBitForBit) {
  for (const char* role : {"dem", "shell"}) {
    const std::string log = dir_ + "/replay-" + role + ".log";
    EXPECT_EQ(run({bin("coupled_mass"), "replay", out_ + "/trace/" + role + ".trace"}, log), 0)
        << read_file(log);
    EXPECT_THAT(read_file(log), HasSubstr("replayed 200 windows; 200 replies compared from "
                                          "window 0, all equal to the recording (tolerance 0)"));
  }
}

// Alter one recorded value: the replay must name window, interval, field and both values.
TEST_F(Recorded, ReplayNamesTheFirstDifference) {
  namespace v1 = dfb::protocol::v1;
  const std::string path = out_ + "/trace/dem.trace";
  auto records = dfb::trace::read(path);
  const std::string altered = dir_ + "/altered.trace";
  {
    dfb::trace::Writer w(altered);
    for (auto& r : records) {
      v1::Envelope e;
      e.ParseFromString(r.bytes);
      if (r.direction == dfb::trace::Direction::from_solver && e.has_report() &&
          e.report().window() == 7) {
        (*e.mutable_report()->mutable_diagnostics()->mutable_figures())["position"] += 1e-9;
        r.bytes = e.SerializeAsString();
      }
      w.write(r.direction, r.window, r.bytes.data(), r.bytes.size());
    }
  }
  const std::string log = dir_ + "/diff.log";
  EXPECT_EQ(run({bin("coupled_mass"), "replay", altered}, log), 1);
  EXPECT_THAT(read_file(log),
              HasSubstr("first difference at window 7 interval 1: figure position"));
  EXPECT_THAT(read_file(log), HasSubstr("(tolerance 0)"));
  // A relative tolerance above the change (1e-9 on a position of order 0.1) accepts it.
  EXPECT_EQ(run({bin("coupled_mass"), "replay", altered, "--tolerance", "1e-6"}, log), 0);
  // Comparing only from window 8 on skips it.
  EXPECT_EQ(run({bin("coupled_mass"), "replay", altered, "--from-window", "8"}, log), 0);
}

TEST_F(Recorded, ReplaySubstitutePlaysTheShellBackInALiveRun) {
  std::string scene = scene_variant(
      "lifecycle_dem_shell.yaml", dir_ + "/replayed.yaml",
      {{"fault: none", "velocity: 0.0"},
       {"    command: coupled_mass\n    options: {mass: 2.0, position: 1.2, velocity: 0.5, dt: "
        "1.0e-4}",
        "    command: replay_solver\n    options: {trace: " + out_ + "/trace/shell.trace}"}});
  std::string out = dir_ + "/replayed";
  ASSERT_EQ(orchestrate(scene, out), 0) << read_file(out + ".log");
  auto live = report(out)["final_figures"], recorded = report(out_)["final_figures"];
  EXPECT_EQ(live["dem.position"], recorded["dem.position"]);
  EXPECT_EQ(live["shell.position"], recorded["shell.position"]);
  EXPECT_EQ(live["shell.input_deviation"].get<double>(), 0.0);
}

}  // namespace
