#include "robot_io/fakes/fake_uvc_camera.h"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/mman.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace naoloop::fakes {
namespace {

constexpr std::size_t kPageBytes = 4096;

std::size_t page_aligned(std::size_t bytes) { return (bytes + kPageBytes - 1) / kPageBytes * kPageBytes; }

int fail(int error) {
  errno = error;
  return -1;
}

const char* request_name(unsigned long request) {
  switch (request) {
    case VIDIOC_QUERYCAP:
      return "VIDIOC_QUERYCAP";
    case VIDIOC_ENUM_FMT:
      return "VIDIOC_ENUM_FMT";
    case VIDIOC_G_FMT:
      return "VIDIOC_G_FMT";
    case VIDIOC_S_FMT:
      return "VIDIOC_S_FMT";
    case VIDIOC_TRY_FMT:
      return "VIDIOC_TRY_FMT";
    case VIDIOC_G_PARM:
      return "VIDIOC_G_PARM";
    case VIDIOC_S_PARM:
      return "VIDIOC_S_PARM";
    case VIDIOC_QUERYCTRL:
      return "VIDIOC_QUERYCTRL";
    case VIDIOC_G_CTRL:
      return "VIDIOC_G_CTRL";
    case VIDIOC_S_CTRL:
      return "VIDIOC_S_CTRL";
    case VIDIOC_REQBUFS:
      return "VIDIOC_REQBUFS";
    case VIDIOC_QUERYBUF:
      return "VIDIOC_QUERYBUF";
    case VIDIOC_QBUF:
      return "VIDIOC_QBUF";
    case VIDIOC_DQBUF:
      return "VIDIOC_DQBUF";
    case VIDIOC_STREAMON:
      return "VIDIOC_STREAMON";
    case VIDIOC_STREAMOFF:
      return "VIDIOC_STREAMOFF";
    default:
      return "VIDIOC_?";
  }
}

void copy_text(__u8* target, std::size_t size, const std::string& text) {
  std::memset(target, 0, size);
  std::memcpy(target, text.data(), std::min(size - 1, text.size()));
}

}  // namespace

enum class BufferState { kDequeued, kQueued, kDone };

struct FakeUvcCamera::Device {
  std::string path;
  FakeCameraSpec spec;
  bool v4l2 = true;
  bool busy = false;
  bool stalled = false;
  int corrupt_left = 0;
  std::vector<std::string> calls;
  int width_px = 640;
  int height_px = 480;
  int rate_hz = 30;
  bool streaming = false;
  std::int64_t next_frame_ns = 0;
  std::uint32_t sequence = 0;
  struct Buffer {
    std::vector<std::uint8_t> bytes;
    BufferState state = BufferState::kDequeued;
    int mappings = 0;
    std::uint32_t sequence = 0;
    std::uint32_t flags = 0;
    std::int64_t stamp_ns = 0;
    std::int64_t ready_ns = 0;
  };
  std::vector<Buffer> buffers;
  std::deque<std::uint32_t> queued;  // in QBUF order
  std::deque<std::uint32_t> done;    // filled, in capture order

  std::size_t bytes_per_line() const {
    return static_cast<std::size_t>(width_px) * 2 + spec.padding_bytes_per_line;
  }
  std::size_t image_bytes() const { return bytes_per_line() * static_cast<std::size_t>(height_px); }
  FakeControl* control(std::uint32_t id) {
    for (auto& c : spec.controls) {
      if (c.id == id) return &c;
    }
    return nullptr;
  }
  bool ready(std::int64_t now_ns) const { return !done.empty() && buffers[done.front()].ready_ns <= now_ns; }
};

std::vector<FakeControl> FakeCameraSpec::default_controls() {
  return {
      {V4L2_CID_EXPOSURE_AUTO,
       "Auto Exposure",
       V4L2_CTRL_TYPE_MENU,
       0,
       3,
       1,
       V4L2_EXPOSURE_APERTURE_PRIORITY,
       {V4L2_EXPOSURE_MANUAL, V4L2_EXPOSURE_APERTURE_PRIORITY},
       V4L2_EXPOSURE_APERTURE_PRIORITY},
      {V4L2_CID_EXPOSURE_ABSOLUTE, "Exposure, Absolute", V4L2_CTRL_TYPE_INTEGER, 1, 1048576, 1, 512, {}, 512},
      {V4L2_CID_AUTO_WHITE_BALANCE, "White Balance, Automatic", V4L2_CTRL_TYPE_BOOLEAN, 0, 1, 1, 1, {}, 1},
      {V4L2_CID_WHITE_BALANCE_TEMPERATURE,
       "White Balance Temperature",
       V4L2_CTRL_TYPE_INTEGER,
       2500,
       6500,
       1,
       2500,
       {},
       2500},
      {V4L2_CID_GAIN, "Gain", V4L2_CTRL_TYPE_INTEGER, 0, 1023, 1, 32, {}, 32},
      {V4L2_CID_BRIGHTNESS, "Brightness", V4L2_CTRL_TYPE_INTEGER, -255, 255, 1, 0, {}, 0},
      {V4L2_CID_CONTRAST, "Contrast", V4L2_CTRL_TYPE_INTEGER, 0, 255, 1, 32, {}, 32},
      {V4L2_CID_SATURATION, "Saturation", V4L2_CTRL_TYPE_INTEGER, 0, 255, 1, 64, {}, 64},
      {V4L2_CID_HUE, "Hue", V4L2_CTRL_TYPE_INTEGER, -180, 180, 1, 0, {}, 0},
      {V4L2_CID_SHARPNESS, "Sharpness", V4L2_CTRL_TYPE_INTEGER, 0, 9, 1, 4, {}, 4},
  };
}

FakeUvcCamera::FakeUvcCamera() = default;
FakeUvcCamera::~FakeUvcCamera() = default;

void FakeUvcCamera::add_device(const std::string& path, const FakeCameraSpec& spec) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  auto device = std::make_unique<Device>();
  device->path = path;
  device->spec = spec;
  devices_[path] = std::move(device);
}

void FakeUvcCamera::add_non_v4l2(const std::string& path) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  add_device(path);
  devices_[path]->v4l2 = false;
}

void FakeUvcCamera::set_busy(const std::string& path, bool busy) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  devices_.at(path)->busy = busy;
}
void FakeUvcCamera::set_stalled(const std::string& path, bool stalled) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  devices_.at(path)->stalled = stalled;
}
void FakeUvcCamera::corrupt_next(const std::string& path, int count) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  devices_.at(path)->corrupt_left = count;
}

const std::vector<std::string>& FakeUvcCamera::calls(const std::string& path) const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  return devices_.at(path)->calls;
}

std::int32_t FakeUvcCamera::control_value(const std::string& path, std::uint32_t id) const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  for (const auto& c : devices_.at(path)->spec.controls) {
    if (c.id == id) return c.value;
  }
  throw std::out_of_range("no such control");
}

int FakeUvcCamera::open_descriptors() const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  return static_cast<int>(handles_.size());
}

int FakeUvcCamera::mapped_buffers() const {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  int count = 0;
  for (const auto& [path, device] : devices_) {
    for (const auto& buffer : device->buffers) count += buffer.mappings;
  }
  return count;
}

std::vector<std::uint8_t> FakeUvcCamera::test_pattern(int width_px, int height_px, std::uint32_t sequence) {
  // Eight BT.601 colour bars (white, yellow, cyan, green, magenta, red, blue, black) as Y, U, V.
  static const std::uint8_t bars[8][3] = {{235, 128, 128}, {210, 16, 146}, {170, 166, 16}, {145, 54, 34},
                                          {106, 202, 222}, {81, 90, 240},  {41, 240, 110}, {16, 128, 128}};
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(width_px) * height_px * 2);
  const int shift_px = static_cast<int>((sequence * 2) % static_cast<std::uint32_t>(width_px));
  for (int x = 0; x < width_px; x += 2) {
    const int bar = ((x + shift_px) % width_px) * 8 / width_px;
    const std::uint8_t pair[4] = {bars[bar][0], bars[bar][1], bars[bar][0], bars[bar][2]};
    for (int y = 0; y < height_px; ++y) {
      std::memcpy(&bytes[(static_cast<std::size_t>(y) * width_px + x) * 2], pair, 4);
    }
  }
  return bytes;
}

FakeUvcCamera::Device* FakeUvcCamera::device_of(int fd) {
  const auto it = handles_.find(fd);
  return it == handles_.end() ? nullptr : it->second.device;
}

int FakeUvcCamera::open(const char* path, int flags) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  const auto it = devices_.find(path);
  if (it == devices_.end()) return fail(ENOENT);
  Device& device = *it->second;
  device.calls.emplace_back("open");
  const int fd = next_fd_++;
  handles_[fd] = {&device, (flags & O_NONBLOCK) != 0, (flags & O_ACCMODE) != O_RDONLY};
  return fd;
}

int FakeUvcCamera::close(int fd) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  Device* device = device_of(fd);
  if (device == nullptr) return fail(EBADF);
  device->calls.emplace_back("close");
  // Closing the owner stops the stream and frees unmapped buffers (vb2_queue_release).
  device->streaming = false;
  device->queued.clear();
  device->done.clear();
  for (auto& buffer : device->buffers) buffer.state = BufferState::kDequeued;
  if (std::none_of(device->buffers.begin(), device->buffers.end(),
                   [](const auto& b) { return b.mappings > 0; })) {
    device->buffers.clear();
  }
  handles_.erase(fd);
  return 0;
}

int FakeUvcCamera::ioctl(int fd, unsigned long request, void* arg) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  const auto it = handles_.find(fd);
  if (it == handles_.end()) return fail(EBADF);
  Device& device = *it->second.device;
  device.calls.emplace_back(request_name(request));
  if (!device.v4l2) return fail(ENOTTY);
  return handle_ioctl(device, it->second, request, arg);
}

int FakeUvcCamera::handle_ioctl(Device& device, const Handle& handle, unsigned long request, void* arg) {
  switch (request) {
    case VIDIOC_QUERYCAP:
      return query_capabilities(device, arg);
    case VIDIOC_G_FMT:
    case VIDIOC_S_FMT:
    case VIDIOC_TRY_FMT:
      return format(device, request, arg);
    case VIDIOC_G_PARM:
    case VIDIOC_S_PARM:
      return stream_parameters(device, request, arg);
    case VIDIOC_QUERYCTRL:
      return query_control(device, arg);
    case VIDIOC_G_CTRL:
    case VIDIOC_S_CTRL:
      return get_or_set_control(device, request, arg);
    case VIDIOC_REQBUFS:
      return request_buffers(device, arg);
    case VIDIOC_DQBUF:
      return dequeue_buffer(device, handle, arg);
    case VIDIOC_QUERYBUF:
    case VIDIOC_QBUF:
      return query_or_queue_buffer(device, request, arg);
    case VIDIOC_STREAMON:
    case VIDIOC_STREAMOFF:
      return stream_on_or_off(device, request, arg);
    default:
      return fail(ENOTTY);
  }
}

int FakeUvcCamera::query_capabilities(const Device& device, void* arg) {
  const auto& spec = device.spec;
  auto* caps = static_cast<v4l2_capability*>(arg);
  std::memset(caps, 0, sizeof(*caps));
  copy_text(caps->driver, sizeof(caps->driver), "uvcvideo");
  copy_text(caps->card, sizeof(caps->card), spec.card);
  copy_text(caps->bus_info, sizeof(caps->bus_info), "usb-0000:00:14.0-" + device.path);
  caps->version = (6u << 16) | (1u << 8);
  caps->device_caps = (spec.capture ? V4L2_CAP_VIDEO_CAPTURE : V4L2_CAP_META_CAPTURE) |
                      (spec.streaming ? V4L2_CAP_STREAMING : 0u);
  caps->capabilities = caps->device_caps | V4L2_CAP_DEVICE_CAPS;
  return 0;
}

int FakeUvcCamera::format(Device& device, unsigned long request, void* arg) {
  const auto& spec = device.spec;
  auto* format = static_cast<v4l2_format*>(arg);
  if (format->type != V4L2_BUF_TYPE_VIDEO_CAPTURE || !spec.capture) return fail(EINVAL);
  int width = device.width_px;
  int height = device.height_px;
  if (request != VIDIOC_G_FMT) {
    if (request == VIDIOC_S_FMT && (device.busy || !device.buffers.empty())) return fail(EBUSY);
    // uvcvideo's nearest size: the least area outside the intersection of the two rectangles.
    const long want_w = format->fmt.pix.width;
    const long want_h = format->fmt.pix.height;
    long best = -1;
    for (const auto& [w, h] : spec.sizes) {
      const long overlap = std::min<long>(w, want_w) * std::min<long>(h, want_h);
      const long distance = static_cast<long>(w) * h + want_w * want_h - 2 * overlap;
      if (best < 0 || distance < best) {
        best = distance;
        width = w;
        height = h;
      }
    }
  }
  std::memset(&format->fmt.pix, 0, sizeof(format->fmt.pix));
  format->fmt.pix.width = static_cast<__u32>(width);
  format->fmt.pix.height = static_cast<__u32>(height);
  format->fmt.pix.pixelformat = V4L2_PIX_FMT_YUYV;  // the only format: anything else becomes YUYV
  format->fmt.pix.field = V4L2_FIELD_NONE;
  format->fmt.pix.bytesperline = static_cast<__u32>(width * 2 + spec.padding_bytes_per_line);
  format->fmt.pix.sizeimage = format->fmt.pix.bytesperline * static_cast<__u32>(height);
  format->fmt.pix.colorspace = V4L2_COLORSPACE_SRGB;
  if (request == VIDIOC_S_FMT) {
    device.width_px = width;
    device.height_px = height;
  }
  return 0;
}

int FakeUvcCamera::stream_parameters(Device& device, unsigned long request, void* arg) {
  const auto& spec = device.spec;
  auto* parm = static_cast<v4l2_streamparm*>(arg);
  if (parm->type != V4L2_BUF_TYPE_VIDEO_CAPTURE) return fail(EINVAL);
  if (request == VIDIOC_S_PARM) {
    if (device.streaming || device.busy) return fail(EBUSY);
    const auto& interval = parm->parm.capture.timeperframe;
    if (interval.numerator != 0 && interval.denominator != 0) {
      const double want_s = static_cast<double>(interval.numerator) / interval.denominator;
      double best = -1.0;
      for (int rate : spec.rates_hz) {
        const double distance = std::abs(1.0 / rate - want_s);
        if (best < 0.0 || distance < best) {
          best = distance;
          device.rate_hz = rate;
        }
      }
    }
  }
  std::memset(&parm->parm, 0, sizeof(parm->parm));
  parm->parm.capture.capability = V4L2_CAP_TIMEPERFRAME;
  parm->parm.capture.timeperframe = {1, static_cast<__u32>(device.rate_hz)};
  parm->parm.capture.readbuffers = 0;
  return 0;
}

int FakeUvcCamera::query_control(Device& device, void* arg) {
  auto* query = static_cast<v4l2_queryctrl*>(arg);
  const FakeControl* c = device.control(query->id);
  if (c == nullptr) return fail(EINVAL);
  const std::uint32_t id = query->id;
  std::memset(query, 0, sizeof(*query));
  query->id = id;
  query->type = c->type;
  copy_text(query->name, sizeof(query->name), c->name);
  query->minimum = c->minimum;
  query->maximum = c->maximum;
  query->step = c->step;
  query->default_value = c->default_value;
  const FakeControl* exposure_auto = device.control(V4L2_CID_EXPOSURE_AUTO);
  const FakeControl* white_auto = device.control(V4L2_CID_AUTO_WHITE_BALANCE);
  if ((id == V4L2_CID_EXPOSURE_ABSOLUTE && exposure_auto && exposure_auto->value != V4L2_EXPOSURE_MANUAL) ||
      (id == V4L2_CID_WHITE_BALANCE_TEMPERATURE && white_auto && white_auto->value != 0)) {
    query->flags |= V4L2_CTRL_FLAG_INACTIVE;
  }
  return 0;
}

int FakeUvcCamera::get_or_set_control(Device& device, unsigned long request, void* arg) {
  auto* control = static_cast<v4l2_control*>(arg);
  FakeControl* c = device.control(control->id);
  if (c == nullptr) return fail(EINVAL);
  if (request == VIDIOC_G_CTRL) {
    control->value = c->value;
    return 0;
  }
  if (c->type == V4L2_CTRL_TYPE_MENU) {
    if (std::find(c->menu.begin(), c->menu.end(), control->value) == c->menu.end()) return fail(EINVAL);
    c->value = control->value;
  } else {
    c->value = std::clamp(control->value, c->minimum, c->maximum);  // uvcvideo clamps integers
  }
  return 0;
}

int FakeUvcCamera::request_buffers(Device& device, void* arg) {
  auto* request_buffers = static_cast<v4l2_requestbuffers*>(arg);
  if (request_buffers->type != V4L2_BUF_TYPE_VIDEO_CAPTURE) return fail(EINVAL);
  if (request_buffers->memory != V4L2_MEMORY_MMAP) return fail(EINVAL);
  if (device.busy || device.streaming) return fail(EBUSY);
  for (const auto& buffer : device.buffers) {
    if (buffer.mappings > 0) return fail(EBUSY);  // "memory in use, cannot free"
  }
  device.buffers.clear();
  device.queued.clear();
  device.done.clear();
  if (request_buffers->count == 0) return 0;
  request_buffers->count = std::clamp<__u32>(request_buffers->count, 2, 32);
  device.buffers.resize(request_buffers->count);
  for (auto& buffer : device.buffers) buffer.bytes.assign(page_aligned(device.image_bytes()), 0);
  return 0;
}

int FakeUvcCamera::dequeue_buffer(Device& device, const Handle& handle, void* arg) {
  const auto& spec = device.spec;
  auto* buffer = static_cast<v4l2_buffer*>(arg);
  if (buffer->type != V4L2_BUF_TYPE_VIDEO_CAPTURE) return fail(EINVAL);
  if (buffer->memory != V4L2_MEMORY_MMAP || !device.streaming) return fail(EINVAL);
  if (!device.ready(monotonic_ns_)) {
    if (handle.nonblocking || device.stalled || device.queued.empty()) return fail(EAGAIN);
    advance_ns(std::max<std::int64_t>(0, device.next_frame_ns + spec.latency_ns - monotonic_ns_));
  }
  const std::uint32_t index = device.done.front();
  device.done.pop_front();
  auto& b = device.buffers[index];
  b.state = BufferState::kDequeued;
  std::memset(buffer, 0, sizeof(*buffer));
  buffer->type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  buffer->memory = V4L2_MEMORY_MMAP;
  buffer->index = index;
  buffer->bytesused = static_cast<__u32>(device.image_bytes());
  buffer->length = static_cast<__u32>(b.bytes.size());
  buffer->m.offset = static_cast<__u32>(index * b.bytes.size());
  buffer->field = V4L2_FIELD_NONE;
  buffer->sequence = b.sequence;
  buffer->flags =
      b.flags | V4L2_BUF_FLAG_MAPPED | V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC | V4L2_BUF_FLAG_TSTAMP_SRC_SOE;
  buffer->timestamp.tv_sec = b.stamp_ns / 1000000000LL;
  buffer->timestamp.tv_usec = (b.stamp_ns % 1000000000LL) / 1000;
  return 0;
}

int FakeUvcCamera::query_or_queue_buffer(Device& device, unsigned long request, void* arg) {
  auto* buffer = static_cast<v4l2_buffer*>(arg);
  if (buffer->type != V4L2_BUF_TYPE_VIDEO_CAPTURE) return fail(EINVAL);
  if (buffer->memory != V4L2_MEMORY_MMAP || buffer->index >= device.buffers.size()) return fail(EINVAL);
  auto& b = device.buffers[buffer->index];
  if (request == VIDIOC_QBUF) {
    if (b.state != BufferState::kDequeued) return fail(EINVAL);  // already queued or not yet dequeued
    b.state = BufferState::kQueued;
    device.queued.push_back(buffer->index);
  }
  const std::uint32_t index = buffer->index;
  std::memset(buffer, 0, sizeof(*buffer));
  buffer->type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  buffer->memory = V4L2_MEMORY_MMAP;
  buffer->index = index;
  buffer->length = static_cast<__u32>(b.bytes.size());
  buffer->m.offset = static_cast<__u32>(index * b.bytes.size());
  buffer->flags = V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC | (b.mappings > 0 ? V4L2_BUF_FLAG_MAPPED : 0u) |
                  (b.state == BufferState::kQueued ? V4L2_BUF_FLAG_QUEUED : 0u) |
                  (b.state == BufferState::kDone ? V4L2_BUF_FLAG_DONE : 0u);
  return 0;
}

int FakeUvcCamera::stream_on_or_off(Device& device, unsigned long request, void* arg) {
  const int type = *static_cast<int*>(arg);
  if (type != V4L2_BUF_TYPE_VIDEO_CAPTURE) return fail(EINVAL);
  if (request == VIDIOC_STREAMON) {
    if (device.buffers.empty()) return fail(EINVAL);
    if (device.busy) return fail(EBUSY);
    if (device.streaming) return 0;
    device.streaming = true;
    device.sequence = 0;
    device.next_frame_ns = monotonic_ns_ + 1000000000LL / device.rate_hz;
    return 0;
  }
  device.streaming = false;
  device.queued.clear();
  device.done.clear();
  for (auto& buffer : device.buffers) buffer.state = BufferState::kDequeued;
  return 0;
}

void* FakeUvcCamera::mmap(std::size_t length, int prot, int flags, int fd, off_t offset) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  Device* device = device_of(fd);
  if (device == nullptr) {
    errno = EBADF;
    return MAP_FAILED;
  }
  device->calls.emplace_back("mmap");
  if ((prot & PROT_WRITE) && !handles_.at(fd).writable) {
    errno = EACCES;  // a shared writable mapping of a descriptor opened read-only
    return MAP_FAILED;
  }
  if (!device->v4l2 || device->buffers.empty() || !(flags & MAP_SHARED) || !(prot & PROT_READ)) {
    errno = EINVAL;
    return MAP_FAILED;
  }
  const std::size_t size = device->buffers.front().bytes.size();
  const auto index = static_cast<std::size_t>(offset) / size;
  if (static_cast<std::size_t>(offset) % size != 0 || index >= device->buffers.size() || length > size) {
    errno = EINVAL;
    return MAP_FAILED;
  }
  ++device->buffers[index].mappings;
  return device->buffers[index].bytes.data();
}

int FakeUvcCamera::munmap(void* address, std::size_t length) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  (void)length;
  for (auto& [path, device] : devices_) {
    for (auto& buffer : device->buffers) {
      if (buffer.bytes.data() == address && buffer.mappings > 0) {
        --buffer.mappings;
        device->calls.emplace_back("munmap");
        return 0;
      }
    }
  }
  return fail(EINVAL);
}

int FakeUvcCamera::poll(int fd, short events, short* revents, int timeout_ms) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  Device* device = device_of(fd);
  *revents = 0;
  if (device == nullptr) {
    *revents = POLLNVAL;
    return 1;
  }
  device->calls.emplace_back("poll");
  if (!device->v4l2) {
    *revents = static_cast<short>(events & (POLLIN | POLLOUT));  // a regular file is always ready
    return *revents ? 1 : 0;
  }
  if (!device->streaming || (device->queued.empty() && device->done.empty())) {
    *revents = POLLERR;
    return 1;
  }
  const std::int64_t timeout_ns = static_cast<std::int64_t>(timeout_ms) * 1000000;
  if (!device->ready(monotonic_ns_)) {
    std::int64_t wait_ns = timeout_ns;
    if (!device->done.empty()) {
      wait_ns = std::min(wait_ns, device->buffers[device->done.front()].ready_ns - monotonic_ns_);
    } else if (!device->stalled) {
      wait_ns = std::min(wait_ns, device->next_frame_ns + device->spec.latency_ns - monotonic_ns_);
    }
    advance_ns(std::max<std::int64_t>(0, wait_ns));
  }
  if (!device->ready(monotonic_ns_)) return 0;
  *revents = static_cast<short>(events & (POLLIN | POLLRDNORM));
  return 1;
}

void FakeUvcCamera::advance_ns(std::int64_t duration_ns) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  monotonic_ns_ += duration_ns;
  for (auto& [path, device] : devices_) deliver(*device, monotonic_ns_);
}

void FakeUvcCamera::deliver(Device& device, std::int64_t until_ns) {
  if (!device.streaming || device.stalled) return;
  const std::int64_t period_ns = 1000000000LL / device.rate_hz;
  // A frame is captured from next_frame_ns and is ready latency_ns later.
  while (device.next_frame_ns + device.spec.latency_ns <= until_ns) {
    const std::uint32_t sequence = device.sequence++;
    if (!device.queued.empty()) {
      const std::uint32_t index = device.queued.front();
      device.queued.pop_front();
      auto& buffer = device.buffers[index];
      const auto image = test_pattern(device.width_px, device.height_px, sequence);
      const std::size_t row_bytes = static_cast<std::size_t>(device.width_px) * 2;
      for (int row = 0; row < device.height_px; ++row) {
        std::memcpy(buffer.bytes.data() + row * device.bytes_per_line(), image.data() + row * row_bytes,
                    row_bytes);
      }
      buffer.state = BufferState::kDone;
      buffer.sequence = sequence;
      buffer.stamp_ns = device.next_frame_ns;
      buffer.ready_ns = device.next_frame_ns + device.spec.latency_ns;
      buffer.flags = 0;
      if (device.corrupt_left > 0) {
        --device.corrupt_left;
        buffer.flags = V4L2_BUF_FLAG_ERROR;
      }
      device.done.push_back(index);
    }
    device.next_frame_ns += period_ns;
  }
}

std::int64_t FakeUvcCamera::clock_ns(clockid_t clock) {
  std::lock_guard<std::recursive_mutex> lock(mutex_);
  return clock == CLOCK_REALTIME ? monotonic_ns_ + kRealtimeOffsetNs : monotonic_ns_;
}

}  // namespace naoloop::fakes
