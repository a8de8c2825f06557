// Internal to dfb_io (fields.cpp): the frame file names and the XDMF index of a field series.
#pragma once

#include <cstdint>
#include <string>

namespace dfb::io::detail {

// "NAME_00000012.h5" (at least 8 digits).
std::string frame_file_name(const std::string& name, std::uint64_t index);

// Rewrites DIRECTORY/NAME.xdmf (temporary + rename) from the frame files present in
// DIRECTORY/NAME/, read back from the files themselves so that frames written by an earlier
// process (before a restart) are listed exactly like the new ones.
void write_xdmf_index(const std::string& directory, const std::string& name);

}  // namespace dfb::io::detail
