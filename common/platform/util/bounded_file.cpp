#include "platform/util/bounded_file.h"

#include <fstream>

#include "platform/util/input_error.h"

namespace naoloop::util {

std::string read_bounded_file(const std::string& path, std::uint64_t max_bytes, const std::string& kind,
                              const std::string& limit_name) {
  std::ifstream in(path, std::ios::binary);
  const std::string cannot_read = "cannot read the " + kind + " file";
  if (!in) throw InputError(path, "", cannot_read);
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw InputError(path, "", cannot_read);
  if (static_cast<std::uint64_t>(size) > max_bytes) {
    throw InputError(path, "",
                     "the " + kind + " file has " + std::to_string(size) + " bytes, more than the " +
                         std::to_string(max_bytes) + " allowed (" + limit_name + ")");
  }
  in.seekg(0);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!in.read(bytes.data(), size)) throw InputError(path, "", cannot_read);
  return bytes;
}

}  // namespace naoloop::util
