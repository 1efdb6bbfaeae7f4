#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>

#include "robot_io/v4l2/device_io.h"

namespace naoloop::v4l2 {

int LibcDeviceIo::open(const char* path, int flags) { return ::open(path, flags); }

int LibcDeviceIo::close(int fd) { return ::close(fd); }

int LibcDeviceIo::ioctl(int fd, unsigned long request, void* arg) {
  int result = 0;
  do {
    result = ::ioctl(fd, request, arg);
  } while (result == -1 && errno == EINTR);
  return result;
}

void* LibcDeviceIo::mmap(std::size_t length, int prot, int flags, int fd, off_t offset) {
  return ::mmap(nullptr, length, prot, flags, fd, offset);
}

int LibcDeviceIo::munmap(void* address, std::size_t length) { return ::munmap(address, length); }

int LibcDeviceIo::poll(int fd, short events, short* revents, int timeout_ms) {
  pollfd entry{fd, events, 0};
  const int result = ::poll(&entry, 1, timeout_ms);
  *revents = entry.revents;
  return result;
}

std::int64_t LibcDeviceIo::clock_ns(clockid_t clock) {
  timespec now{};
  ::clock_gettime(clock, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1000000000LL + now.tv_nsec;
}

}  // namespace naoloop::v4l2
