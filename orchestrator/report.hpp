// The run report: what ran, the time steps chosen and why, and where the wall time went, as
// readable text (report.txt) and JSON (report.json).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "common/coupling/plan.hpp"
#include "orchestrator/peers.hpp"

namespace dfb::orchestrator {

struct SolverSummary {
  std::string role, program, version, command, exit;
  int pid = 0;
  Timing timing;
  double waiting = 0;  // s, run wall time minus busy time: idle while the others computed
  const coupling::RolePlan* plan = nullptr;
};

struct ReportData {
  std::string run_id, run_name, scene_file, out_dir, status;  // status: "completed" or reason
  bool completed = false;
  const coupling::Plan* plan = nullptr;  // null if the run failed before planning
  std::uint64_t windows_done = 0;
  long resumed_from = -1;  // window of the checkpoint resumed from; -1: a fresh run
  // With --record: the trace files' bytes per window, and the messages' own (uncompressed).
  double trace_bytes_per_window = 0, trace_message_bytes_per_window = 0;
  bool trace_compressed = false;  // --record-compress
  double wall_seconds = 0, loop_seconds = 0;
  std::vector<SolverSummary> solvers;
  std::map<std::string, double> final_figures;
};

std::string report_text(const ReportData& data);
std::string report_json(const ReportData& data);
// Writes report.txt and report.json in data.out_dir (each via a temporary file and rename).
void write_report(const ReportData& data);

}  // namespace dfb::orchestrator
