#include "common/log/log.hpp"

#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

namespace dfb::log {
namespace {

Level g_level = Level::info;

spdlog::logger& logger() {
  static std::shared_ptr<spdlog::logger> instance = [] {
    auto l = spdlog::stderr_logger_mt("dfb");
    l->set_pattern("%n: %l: %v");
    l->set_level(spdlog::level::trace);
    l->flush_on(spdlog::level::trace);  // solver logs end up in files read after a crash
    return l;
  }();
  return *instance;
}

spdlog::level::level_enum to_spdlog(Level l) {
  switch (l) {
    case Level::debug:
      return spdlog::level::debug;
    case Level::info:
      return spdlog::level::info;
    case Level::warn:
      return spdlog::level::warn;
    case Level::error:
      return spdlog::level::err;
  }
  return spdlog::level::info;
}

}  // namespace

void set_program(std::string name) {
  logger().set_pattern(name + ": %l: %v");
}
void set_level(Level l) {
  g_level = l;
}
Level level() {
  return g_level;
}

void write(Level l, std::string_view message) {
  if (l < g_level) return;
  logger().log(to_spdlog(l), "{}", message);
}

}  // namespace dfb::log
