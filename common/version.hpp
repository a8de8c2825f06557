// The project's version, shared by every program (Hello.program_version, reports).
#pragma once

namespace dfb {
inline constexpr const char* kVersion = "0.1.0";
}
