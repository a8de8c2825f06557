#include "common/trace/trace.hpp"

#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <stdexcept>

namespace dfb::trace {
namespace {
constexpr char kMagic[] = "DFBTRACE1\n";
constexpr std::size_t kMagicSize = sizeof kMagic - 1;
}  // namespace

Writer::Writer(const std::string& path) : file_(std::fopen(path.c_str(), "wb")), path_(path) {
  if (!file_) throw std::runtime_error(fmt::format("{}: cannot create the trace", path));
  std::fwrite(kMagic, 1, kMagicSize, file_);
  bytes_ = kMagicSize;
}

Writer::~Writer() {
  if (file_) std::fclose(file_);
}

void Writer::write(Direction d, std::uint64_t window, const void* data, std::size_t size) {
  const auto dir = static_cast<std::uint8_t>(d);
  const auto len = static_cast<std::uint32_t>(size);
  bool ok = std::fwrite(&dir, 1, 1, file_) == 1 && std::fwrite(&window, 8, 1, file_) == 1 &&
            std::fwrite(&len, 4, 1, file_) == 1 && std::fwrite(data, 1, size, file_) == size;
  if (!ok) throw std::runtime_error(fmt::format("{}: cannot write the trace (disk full?)", path_));
  bytes_ += 13 + size;
}

std::vector<Record> read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open the trace", path));
  char magic[kMagicSize];
  if (!in.read(magic, kMagicSize) || std::memcmp(magic, kMagic, kMagicSize) != 0)
    throw std::runtime_error(fmt::format("{}: not a trace of this program (bad header)", path));
  std::vector<Record> out;
  while (true) {
    const auto offset = static_cast<long>(in.tellg());
    std::uint8_t dir;
    if (!in.read(reinterpret_cast<char*>(&dir), 1)) break;
    Record r;
    std::uint32_t len = 0;
    if (!in.read(reinterpret_cast<char*>(&r.window), 8) ||
        !in.read(reinterpret_cast<char*>(&len), 4) || dir > 1)
      throw std::runtime_error(fmt::format("{}: damaged record at byte {}", path, offset));
    r.direction = static_cast<Direction>(dir);
    r.bytes.resize(len);
    if (!in.read(r.bytes.data(), len))
      throw std::runtime_error(fmt::format("{}: record at byte {} is cut short", path, offset));
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace dfb::trace
