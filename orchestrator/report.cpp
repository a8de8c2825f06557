#include "orchestrator/report.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

namespace dfb::orchestrator {

std::string report_text(const ReportData& d) {
  std::string out = fmt::format("Run report: {} (run id {})\n", d.run_name, d.run_id);
  out += fmt::format("scene:   {}\noutputs: {}\nstatus:  {}\n", d.scene_file, d.out_dir,
                     d.completed ? "completed" : "FAILED: " + d.status);
  if (d.trace_bytes_per_window > 0)
    out += fmt::format(
        "trace:   {}/trace, {:.0f} bytes per window{}\n", d.out_dir, d.trace_bytes_per_window,
        d.trace_compressed
            ? fmt::format(" (compressed from {:.0f})", d.trace_message_bytes_per_window)
            : "");
  if (d.resumed_from >= 0)
    out += fmt::format("resumed: from the checkpoint of window {}\n", d.resumed_from);
  out += "\nSolvers\n";
  for (const auto& s : d.solvers)
    out += fmt::format("  {:<6} {} {}  ({})\n         command: {}\n", s.role, s.program, s.version,
                       s.exit, s.command);
  if (d.plan) {
    const auto& p = *d.plan;
    out += "\nTime steps\n";
    out += fmt::format("  window   {:.6g} s x {} windows ({} done), set by {}\n", p.window_dt,
                       p.windows, d.windows_done, p.window_reason);
    out += fmt::format("  schedule {}; {} DEM/shell exchange(s) per window\n",
                       coupling::schedule_name(p.schedule), p.exchanges);
    for (const auto& s : d.solvers) {
      if (!s.plan || !s.plan->present) continue;
      out += fmt::format(
          "  {:<6}   dt {:.6g} s, {} step(s) per interval; stable step {:.6g} s "
          "set by {}; margin dt/stable = {:.3f}\n",
          s.role, s.plan->dt, s.plan->steps_per_interval, s.plan->stable.dt,
          s.plan->stable.criterion, s.plan->margin());
    }
  }
  out += fmt::format("\nWall time ({:.3f} s in all, {:.3f} s in the window loop)\n", d.wall_seconds,
                     d.loop_seconds);
  out += "  solver   compute s  exchange s   waiting s  requests\n";
  for (const auto& s : d.solvers)
    out += fmt::format("  {:<6} {:>11.4f} {:>11.4f} {:>11.4f} {:>9}\n", s.role, s.timing.compute,
                       s.timing.exchange, s.waiting, s.timing.requests);
  out +=
      "  (compute: inside the solver; exchange: round trips minus compute, i.e. messages and\n"
      "   transport; waiting: window-loop time the solver sat idle while others computed)\n";
  if (!d.final_figures.empty()) {
    out += "\nFinal figures\n";
    for (const auto& [k, v] : d.final_figures) out += fmt::format("  {:<40} {:.6g}\n", k, v);
  }
  return out;
}

std::string report_json(const ReportData& d) {
  using nlohmann::json;
  json j = {{"run_id", d.run_id},
            {"run_name", d.run_name},
            {"scene", d.scene_file},
            {"out_dir", d.out_dir},
            {"completed", d.completed},
            {"status", d.completed ? "completed" : d.status},
            {"windows_done", d.windows_done},
            {"wall_seconds", d.wall_seconds},
            {"loop_seconds", d.loop_seconds},
            {"final_figures", d.final_figures},
            {"resumed_from_window", d.resumed_from},
            {"trace_bytes_per_window", d.trace_bytes_per_window},
            {"trace_message_bytes_per_window", d.trace_message_bytes_per_window},
            {"trace_compressed", d.trace_compressed}};
  if (d.plan)
    j["plan"] = {{"window_dt", d.plan->window_dt},
                 {"windows", d.plan->windows},
                 {"window_reason", d.plan->window_reason},
                 {"exchanges_per_window", d.plan->exchanges},
                 {"schedule", coupling::schedule_name(d.plan->schedule)}};
  json solvers = json::array();
  for (const auto& s : d.solvers) {
    json e = {{"role", s.role},
              {"program", s.program},
              {"version", s.version},
              {"command", s.command},
              {"exit", s.exit},
              {"pid", s.pid},
              {"wall",
               {{"compute", s.timing.compute},
                {"exchange", s.timing.exchange},
                {"waiting", s.waiting},
                {"requests", s.timing.requests}}}};
    if (s.plan && s.plan->present)
      e["time_step"] = {{"dt", s.plan->dt},
                        {"steps_per_interval", s.plan->steps_per_interval},
                        {"stable_dt", s.plan->stable.dt},
                        {"criterion", s.plan->stable.criterion},
                        {"margin", s.plan->margin()}};
    solvers.push_back(e);
  }
  j["solvers"] = solvers;
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

namespace {
void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
}
}  // namespace

void write_report(const ReportData& d) {
  write_atomically(d.out_dir + "/report.txt", report_text(d));
  write_atomically(d.out_dir + "/report.json", report_json(d));
}

}  // namespace dfb::orchestrator
