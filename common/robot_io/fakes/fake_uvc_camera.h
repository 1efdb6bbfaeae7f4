// A fake UVC camera behind the DeviceIo interface (robot_io/v4l2/device_io.h), for tests: the
// capture code under test (v4l2/capture.h) is the code that runs on the robot; only the system
// calls below it are replaced. A test double: no production library links it.
//
// It implements the V4L2 semantics of a UVC camera driven by uvcvideo + videobuf2, in memory:
//   open        ENOENT for an unknown path; a path added with
//               add_non_v4l2() opens, and answers every ioctl with ENOTTY (a regular file, /dev/null)
//   QUERYCAP    driver "uvcvideo", capture + streaming (each can be removed)
//   S_FMT/G_FMT/TRY_FMT  YUYV only (another pixel format is replaced by YUYV, as uvcvideo does); a
//               size it lacks is replaced by its nearest size (uvcvideo's rule); EBUSY while
//               buffers are allocated or another process streams (busy())
//   S_PARM/G_PARM  the nearest frame interval of those offered (30, 15 Hz by default)
//   QUERYCTRL/G_CTRL/S_CTRL  integer controls clamped to their range (as uvcvideo does), menus and
//               unknown ids EINVAL; the manual exposure / white balance are flagged inactive while
//               their automatic mode is on
//   REQBUFS     MMAP only (EINVAL otherwise); count clamped to [2, 32]; EBUSY while streaming or
//               while a buffer is still mapped when freeing; 0 frees
//   QUERYBUF/mmap  offsets of page-aligned buffers; a wrong offset or length EINVAL
//               (a writable shared mapping of a descriptor opened read-only: EACCES)
//   QBUF/DQBUF  EINVAL for a bad index or a buffer already queued; DQBUF EINVAL when not
//               streaming, EAGAIN (O_NONBLOCK) when no frame is done
//   STREAMON/OFF  EINVAL without buffers; STREAMOFF returns every buffer to the application
//   poll        POLLERR when not streaming or nothing is queued; else waits for the next frame
// Time is virtual and only advances in poll() (or advance_ns()): a frame is due every 1/rate s; it
// fills the oldest queued buffer (sequence number, V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC stamp at the
// frame's start, `latency_ns` before it becomes ready); a frame due with nothing queued is
// dropped (the sequence number still counts it). Images are YUYV colour bars shifted by two
// pixels per frame (test_pattern()). Every call is logged by name (calls()). Thread-safe.
#pragma once

#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "robot_io/v4l2/device_io.h"

namespace naoloop::fakes {

struct FakeControl {
  std::uint32_t id = 0;
  std::string name;
  std::uint32_t type = 0;  // V4L2_CTRL_TYPE_*
  std::int32_t minimum = 0;
  std::int32_t maximum = 0;
  std::int32_t step = 1;
  std::int32_t default_value = 0;
  std::vector<std::int32_t> menu;  // the valid values of a menu control
  std::int32_t value = 0;
};

struct FakeCameraSpec {
  std::string card = "Fake NAO V6 camera";
  bool capture = true;
  bool streaming = true;
  std::vector<std::pair<int, int>> sizes = {{320, 240}, {640, 480}, {1280, 960}, {2560, 1920}};
  std::vector<int> rates_hz = {30, 15};
  int padding_bytes_per_line = 0;  // bytesperline = width * 2 + this
  std::int64_t latency_ns = 8000000;
  std::vector<FakeControl> controls = default_controls();

  // The controls of the NAO V6 camera as uvcvideo maps them (ranges of the OV5640 firmware).
  static std::vector<FakeControl> default_controls();
};

class FakeUvcCamera final : public v4l2::DeviceIo {
 public:
  FakeUvcCamera();
  ~FakeUvcCamera() override;

  void add_device(const std::string& path, const FakeCameraSpec& spec = {});
  // A path that opens but is not a V4L2 device (every ioctl: ENOTTY).
  void add_non_v4l2(const std::string& path);
  // Another process holds the device's stream: S_FMT, REQBUFS and STREAMON answer EBUSY.
  void set_busy(const std::string& path, bool busy);
  // The camera stops delivering frames (a hung sensor): poll times out.
  void set_stalled(const std::string& path, bool stalled);
  // The next `count` frames arrive with V4L2_BUF_FLAG_ERROR (a broken USB transfer).
  void corrupt_next(const std::string& path, int count);

  // Lets virtual time pass: frames due meanwhile fill queued buffers or are dropped.
  void advance_ns(std::int64_t duration_ns);
  std::int64_t monotonic_ns() const { return monotonic_ns_; }
  static constexpr std::int64_t kRealtimeOffsetNs = 1700000000000000000LL;  // realtime = monotonic + this

  // What a device saw: "open", "VIDIOC_QUERYCAP", ..., "mmap", "munmap", "poll", "close".
  const std::vector<std::string>& calls(const std::string& path) const;
  std::int32_t control_value(const std::string& path, std::uint32_t id) const;
  int open_descriptors() const;
  int mapped_buffers() const;
  // The image bytes of frame `sequence` at width x height (YUYV, width * 2 bytes a row).
  static std::vector<std::uint8_t> test_pattern(int width_px, int height_px, std::uint32_t sequence);

  int open(const char* path, int flags) override;
  int close(int fd) override;
  int ioctl(int fd, unsigned long request, void* arg) override;
  void* mmap(std::size_t length, int prot, int flags, int fd, off_t offset) override;
  int munmap(void* address, std::size_t length) override;
  int poll(int fd, short events, short* revents, int timeout_ms) override;
  std::int64_t clock_ns(clockid_t clock) override;

 private:
  struct Device;
  struct Handle {
    Device* device = nullptr;
    bool nonblocking = false;
    bool writable = false;
  };
  Device* device_of(int fd);
  // One ioctl: logged and checked by ioctl(), dispatched here to one family of requests each
  // (`arg` as V4L2 defines it for `request`); 0 or fail(errno) as the driver answers.
  int handle_ioctl(Device& device, const Handle& handle, unsigned long request, void* arg);
  int query_capabilities(const Device& device, void* arg);
  int format(Device& device, unsigned long request, void* arg);             // G_FMT, S_FMT, TRY_FMT
  int stream_parameters(Device& device, unsigned long request, void* arg);  // G_PARM, S_PARM
  int query_control(Device& device, void* arg);
  int get_or_set_control(Device& device, unsigned long request, void* arg);
  int request_buffers(Device& device, void* arg);
  int dequeue_buffer(Device& device, const Handle& handle, void* arg);
  int query_or_queue_buffer(Device& device, unsigned long request, void* arg);  // QUERYBUF, QBUF
  int stream_on_or_off(Device& device, unsigned long request, void* arg);
  void deliver(Device& device, std::int64_t until_ns);

  mutable std::recursive_mutex mutex_;  // every call: capture threads share one fake
  std::map<std::string, std::unique_ptr<Device>> devices_;
  std::map<int, Handle> handles_;
  int next_fd_ = 100;
  std::int64_t monotonic_ns_ = 1000000000000LL;  // 1000 s since boot
};

}  // namespace naoloop::fakes
