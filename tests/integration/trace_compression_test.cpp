// Compressed traces (orchestrator run --record-compress): each message deflated on its own, so
// the trace is smaller, reads back to the same messages as a plain one, can still be read from
// a given window on without inflating what comes before, and replays (`<solver> replay`,
// replay_solver) exactly as the plain trace does.
#include <gmock/gmock.h>
#include <google/protobuf/util/message_differencer.h>
#include <gtest/gtest.h>

#include "common/trace/trace.hpp"
#include "messages.pb.h"
#include "tests/integration/harness.hpp"

namespace {
using namespace dfb::testing;
using ::testing::HasSubstr;
namespace fs = std::filesystem;
namespace v1 = dfb::protocol::v1;
using google::protobuf::util::MessageDifferencer;

// The demo (real DEM grains against the real shell barrier), first 0.02 s, recorded twice.
class CompressedTrace : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fresh_dir("trace-z");
    std::string text = read_file(std::string(DFB_SHIPPED_SCENES_DIR) + "/demo.yaml");
    text.replace(text.find("duration: 0.3"), 13, "duration: 0.02");
    scene_ = dir_ + "/demo.yaml";
    std::ofstream(scene_) << text;
    for (const auto& [out, flag] :
         {std::pair{plain(), "--record"}, {zipped(), "--record-compress"}})
      ASSERT_EQ(
          run({bin("orchestrator"), "run", scene_, "--out", out, "--quiet", flag}, out + ".log"), 0)
          << read_file(out + ".log");
  }
  static std::string plain() { return dir_ + "/plain"; }
  static std::string zipped() { return dir_ + "/zipped"; }
  static inline std::string dir_, scene_;
};

TEST_F(CompressedTrace, IsSmallerAndHoldsTheSameMessages) {
  for (const char* role : {"dem", "shell"}) {
    const std::string p = plain() + "/trace/" + role + ".trace";
    const std::string z = zipped() + "/trace/" + role + ".trace";
    EXPECT_LT(fs::file_size(z), fs::file_size(p) * 9 / 10) << role;
    const auto a = dfb::trace::read(p), b = dfb::trace::read(z);
    ASSERT_EQ(a.size(), b.size()) << role;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].direction, b[i].direction);
      EXPECT_EQ(a[i].window, b[i].window);
      // The two runs differ in their run ids, folders, pids and compute times; the inputs
      // given and the outputs returned are the same.
      v1::Envelope ea, eb;
      ASSERT_TRUE(ea.ParseFromString(a[i].bytes) && eb.ParseFromString(b[i].bytes));
      if (ea.has_advance()) {
        EXPECT_TRUE(MessageDifferencer::Equals(ea.advance(), eb.advance())) << role << " " << i;
      }
      if (ea.has_report()) {
        EXPECT_TRUE(MessageDifferencer::Equals(ea.report().outputs(), eb.report().outputs()))
            << role << " record " << i;
      }
    }
    // Written compressed again, the plain trace reads back to the same bytes.
    const std::string again = dir_ + "/again-" + role + ".trace";
    {
      dfb::trace::Writer w(again, true);
      for (const auto& r : a) w.write(r.direction, r.window, r.bytes.data(), r.bytes.size());
    }
    const auto c = dfb::trace::read(again);
    ASSERT_EQ(c.size(), a.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(c[i].bytes, a[i].bytes) << i;
  }
}

TEST_F(CompressedTrace, SizePerWindowIsReportedForBothForms) {
  const auto p = report(plain()), z = report(zipped());
  EXPECT_FALSE(p["trace_compressed"].get<bool>());
  EXPECT_TRUE(z["trace_compressed"].get<bool>());
  EXPECT_LT(z["trace_bytes_per_window"].get<double>(), p["trace_bytes_per_window"].get<double>());
  // The messages themselves differ only in a few bytes (the run folder's name, pids).
  EXPECT_NEAR(z["trace_message_bytes_per_window"].get<double>(),
              p["trace_message_bytes_per_window"].get<double>(),
              1e-3 * p["trace_message_bytes_per_window"].get<double>());
  EXPECT_THAT(read_file(zipped() + "/report.txt"), HasSubstr("bytes per window (compressed from"));
  // The runs themselves are the same: recording changes nothing.
  EXPECT_EQ(read_file(plain() + "/series.h5"), read_file(zipped() + "/series.h5"));
}

TEST_F(CompressedTrace, ReplaysAloneExactlyAsThePlainTrace) {
  for (const std::string role : {"dem", "shell"}) {
    std::string said[2];
    for (int i = 0; i < 2; ++i) {
      const std::string out = i == 0 ? plain() : zipped();
      const std::string log = out + "-replay-" + role + ".log";
      EXPECT_EQ(run({bin(role + "_solver"), "replay", out + "/trace/" + role + ".trace"}, log), 0)
          << read_file(log);
      said[i] = read_file(log);
      said[i] = said[i].substr(said[i].find(": replayed "));
    }
    EXPECT_THAT(said[1], HasSubstr("all equal to the recording (tolerance 0)"));
    EXPECT_EQ(said[0], said[1]) << role;
  }
}

TEST_F(CompressedTrace, ReplaySubstitutePlaysACompressedTraceBack) {
  std::string text = read_file(scene_);
  text.replace(text.find("command: shell_solver"), 21,
               "command: replay_solver\n    options: {trace: " + zipped() + "/trace/shell.trace}");
  const std::string scene = dir_ + "/replayed.yaml", out = dir_ + "/replayed";
  std::ofstream(scene) << text;
  ASSERT_EQ(orchestrate(scene, out), 0) << read_file(out + ".log");
  auto live = report(out)["final_figures"], recorded = report(zipped())["final_figures"];
  EXPECT_EQ(live["dem.kinetic_energy"], recorded["dem.kinetic_energy"]);
  EXPECT_EQ(live["shell.input_deviation"].get<double>(), 0.0);
}

// A reader finds the records of a window from the record headers alone, in both forms.
TEST_F(CompressedTrace, ReaderSkipsToAWindow) {
  for (const std::string& out : {plain(), zipped()}) {
    const std::string path = out + "/trace/dem.trace";
    const auto all = dfb::trace::read(path);
    dfb::trace::Reader reader(path);
    EXPECT_EQ(reader.compressed(), out == zipped());
    ASSERT_TRUE(reader.skip_to_window(7));
    dfb::trace::Record r;
    ASSERT_TRUE(reader.next(r));
    auto first = std::find_if(all.begin(), all.end(), [](const auto& x) { return x.window >= 7; });
    ASSERT_NE(first, all.end());
    EXPECT_EQ(r.window, first->window);
    EXPECT_EQ(r.bytes, first->bytes);
    EXPECT_FALSE(reader.skip_to_window(1u << 30));
  }
}

TEST(TraceFiles, DamagedCompressedRecordIsNamed) {
  const std::string dir = fresh_dir("trace-damaged"), path = dir + "/x.trace";
  {
    dfb::trace::Writer w(path, true);
    const std::string message(400, 'a');  // compresses well
    w.write(dfb::trace::Direction::to_solver, 0, message.data(), message.size());
    w.write(dfb::trace::Direction::from_solver, 0, message.data(), message.size());
    EXPECT_LT(w.bytes_written(), 200u);
    EXPECT_EQ(w.message_bytes(), 800u);
  }
  std::string bytes = read_file(path);
  bytes[10 + 17 + 3] ^= 0x55;  // inside the first record's deflated bytes
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    dfb::trace::read(path);
    ADD_FAILURE() << "a damaged record was read";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path + ": record at byte 10 "));
  }
  std::ofstream(path, std::ios::binary) << "not a trace";
  try {
    dfb::trace::read(path);
    ADD_FAILURE() << "a non-trace was read";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("not a trace of this program"));
  }
}

}  // namespace
