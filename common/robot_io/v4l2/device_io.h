// The system calls a V4L2 camera is driven through, behind one small interface, so the capture code
// that runs on the robot (capture.h) runs unchanged against the fake camera of the tests
// (fake_uvc_camera.h).
//
// Every call keeps the libc contract: it returns what libc returns (-1, MAP_FAILED) and sets errno
// on failure. LibcDeviceIo forwards to libc; a fake implements the same semantics in memory.
#pragma once

#include <poll.h>
#include <sys/types.h>
#include <time.h>

#include <cstddef>
#include <cstdint>

namespace naoloop::v4l2 {

class DeviceIo {
 public:
  virtual ~DeviceIo() = default;
  virtual int open(const char* path, int flags) = 0;
  virtual int close(int fd) = 0;
  // `request` is a VIDIOC_* code, `arg` its struct.
  virtual int ioctl(int fd, unsigned long request, void* arg) = 0;
  virtual void* mmap(std::size_t length, int prot, int flags, int fd, off_t offset) = 0;
  virtual int munmap(void* address, std::size_t length) = 0;
  // One descriptor: returns 1 (revents set), 0 on timeout, -1 on error.
  virtual int poll(int fd, short events, short* revents, int timeout_ms) = 0;
  // clock_gettime of CLOCK_MONOTONIC or CLOCK_REALTIME, in nanoseconds.
  virtual std::int64_t clock_ns(clockid_t clock) = 0;
};

// The real system calls (ioctl retried on EINTR).
class LibcDeviceIo final : public DeviceIo {
 public:
  int open(const char* path, int flags) override;
  int close(int fd) override;
  int ioctl(int fd, unsigned long request, void* arg) override;
  void* mmap(std::size_t length, int prot, int flags, int fd, off_t offset) override;
  int munmap(void* address, std::size_t length) override;
  int poll(int fd, short events, short* revents, int timeout_ms) override;
  std::int64_t clock_ns(clockid_t clock) override;
};

}  // namespace naoloop::v4l2
