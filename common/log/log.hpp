// Minimal leveled logging to stderr, prefixed with the program's name so that interleaved
// solver logs stay readable. Kept free of any formatting library in the header.
#pragma once

#include <string>
#include <string_view>

namespace dfb::log {

enum class Level { debug = 0, info = 1, warn = 2, error = 3 };

void set_program(std::string name);
void set_level(Level level);
Level level();

void write(Level level, std::string_view message);
inline void debug(std::string_view m) {
  write(Level::debug, m);
}
inline void info(std::string_view m) {
  write(Level::info, m);
}
inline void warn(std::string_view m) {
  write(Level::warn, m);
}
inline void error(std::string_view m) {
  write(Level::error, m);
}

}  // namespace dfb::log
