#include "platform/util/bounded_file.h"

#include <filesystem>
#include <fstream>
#include <system_error>

#include "platform/util/input_error.h"

namespace naoloop::util {
namespace {

std::string too_long(const std::string& kind, const std::string& size, std::uint64_t max_bytes,
                     const std::string& limit_name) {
  return "the " + kind + " file has " + size + " bytes, more than the " + std::to_string(max_bytes) +
         " allowed (" + limit_name + ")";
}

}  // namespace

std::string read_bounded_file(const std::string& path, std::uint64_t max_bytes, const std::string& kind,
                              const std::string& limit_name) {
  const std::string cannot_read = "cannot read the " + kind + " file";
  // A regular file is refused by its size before a byte is read; a pipe or a device has no size
  // and is read until one byte past the limit.
  std::error_code error;
  if (std::filesystem::is_regular_file(path, error)) {
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    if (!error && size > max_bytes)
      throw InputError(path, "", too_long(kind, std::to_string(size), max_bytes, limit_name));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", cannot_read);
  std::string bytes;
  char block[65536];
  while (in.read(block, sizeof block) || in.gcount() > 0) {
    bytes.append(block, static_cast<std::size_t>(in.gcount()));
    if (bytes.size() > max_bytes)
      throw InputError(path, "",
                       too_long(kind, "more than " + std::to_string(max_bytes), max_bytes, limit_name));
  }
  if (in.bad()) throw InputError(path, "", cannot_read);
  return bytes;
}

}  // namespace naoloop::util
