#include "robot_io/v4l2/capture.h"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/mman.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "platform/util/input_error.h"

namespace naoloop::v4l2 {
namespace {

std::string reason(int error) {
  switch (error) {
    case ENOENT:
      return "no such device (" + std::string(std::strerror(error)) + ")";
    case EACCES:
      return "permission denied (the user needs read and write access, e.g. the group video)";
    case EBUSY:
      return "the device is busy: another process is using it (" + std::string(std::strerror(error)) + ")";
    case ENOTTY:
      return "not a V4L2 device (" + std::string(std::strerror(error)) + ")";
    case ENODEV:
    case ENXIO:
      return "the device is gone (" + std::string(std::strerror(error)) + ")";
    default:
      return std::strerror(error);
  }
}

std::string fourcc_name(std::uint32_t code) {
  std::string text(4, ' ');
  for (int i = 0; i < 4; ++i) text[i] = static_cast<char>((code >> (8 * i)) & 0xff);
  return text;
}

std::string text_of(const __u8* bytes, std::size_t size) {
  std::size_t length = 0;
  while (length < size && bytes[length] != 0) ++length;
  return std::string(reinterpret_cast<const char*>(bytes), length);
}

}  // namespace

V4l2Camera::V4l2Camera(DeviceIo& io, const CameraSettings& settings) : io_(io), settings_(settings) {
  fd_ = io_.open(settings_.device.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd_ < 0) fail_unusable("cannot open", errno);
  try {
    check_capabilities();
    set_format();
    set_rate();
    set_controls();
    map_buffers();
  } catch (...) {
    release();
    throw;
  }
}

V4l2Camera::~V4l2Camera() { release(); }

int V4l2Camera::xioctl(unsigned long request, void* arg) { return io_.ioctl(fd_, request, arg); }

void V4l2Camera::fail_unusable(const std::string& what, int error) const {
  throw util::InputError(settings_.device, "", settings_.name + " camera: " + what + ": " + reason(error));
}

void V4l2Camera::fail_streaming(const std::string& what, int error) const {
  throw std::runtime_error(settings_.device + ": " + settings_.name + " camera: " + what + ": " +
                           reason(error));
}

void V4l2Camera::check_capabilities() {
  v4l2_capability caps{};
  if (xioctl(VIDIOC_QUERYCAP, &caps) < 0) fail_unusable("VIDIOC_QUERYCAP", errno);
  negotiated_.driver = text_of(caps.driver, sizeof(caps.driver));
  negotiated_.card = text_of(caps.card, sizeof(caps.card));
  // device_caps describe this node; capabilities the whole physical device.
  const std::uint32_t node_caps =
      (caps.capabilities & V4L2_CAP_DEVICE_CAPS) ? caps.device_caps : caps.capabilities;
  if (!(node_caps & V4L2_CAP_VIDEO_CAPTURE)) {
    throw util::InputError(settings_.device, "",
                           settings_.name + " camera: not a video capture device (" + negotiated_.driver +
                               ", " + negotiated_.card + ")");
  }
  if (!(node_caps & V4L2_CAP_STREAMING)) {
    throw util::InputError(
        settings_.device, "",
        settings_.name + " camera: the device offers no streaming I/O (memory-mapped buffers)");
  }
}

void V4l2Camera::set_format() {
  v4l2_format format{};
  format.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  format.fmt.pix.width = static_cast<__u32>(settings_.width_px);
  format.fmt.pix.height = static_cast<__u32>(settings_.height_px);
  format.fmt.pix.pixelformat = V4L2_PIX_FMT_YUYV;
  format.fmt.pix.field = V4L2_FIELD_NONE;
  if (xioctl(VIDIOC_S_FMT, &format) < 0) fail_unusable("VIDIOC_S_FMT", errno);
  const auto& pix = format.fmt.pix;
  if (pix.pixelformat != V4L2_PIX_FMT_YUYV) {
    throw util::InputError(settings_.device, "",
                           settings_.name + " camera: the device does not deliver YUYV (it offers " +
                               fourcc_name(pix.pixelformat) + ")");
  }
  if (static_cast<int>(pix.width) != settings_.width_px ||
      static_cast<int>(pix.height) != settings_.height_px) {
    throw util::InputError(settings_.source.empty() ? settings_.device : settings_.source,
                           settings_.key("width_px"),
                           std::to_string(settings_.width_px) + " x " + std::to_string(settings_.height_px) +
                               " is not a size of " + settings_.device + " (it offers " +
                               std::to_string(pix.width) + " x " + std::to_string(pix.height) + " instead)");
  }
  const int row_bytes = settings_.width_px * 2;
  negotiated_.width_px = static_cast<int>(pix.width);
  negotiated_.height_px = static_cast<int>(pix.height);
  negotiated_.bytes_per_line = pix.bytesperline != 0 ? static_cast<int>(pix.bytesperline) : row_bytes;
  negotiated_.image_bytes = static_cast<int>(pix.sizeimage);
  if (negotiated_.bytes_per_line < row_bytes ||
      negotiated_.image_bytes < negotiated_.bytes_per_line * (negotiated_.height_px - 1) + row_bytes) {
    fail_streaming("VIDIOC_S_FMT answered an impossible layout (bytesperline " +
                       std::to_string(negotiated_.bytes_per_line) + ", sizeimage " +
                       std::to_string(negotiated_.image_bytes) + ")",
                   EINVAL);
  }
}

void V4l2Camera::set_rate() {
  v4l2_streamparm parm{};
  parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  // 1 / rate as a fraction the driver can compare with its intervals (30 Hz: 1000 / 30000).
  parm.parm.capture.timeperframe.numerator = 1000;
  parm.parm.capture.timeperframe.denominator = static_cast<__u32>(std::lround(settings_.rate_hz * 1000.0));
  if (xioctl(VIDIOC_S_PARM, &parm) < 0) fail_unusable("VIDIOC_S_PARM", errno);
  const auto& interval = parm.parm.capture.timeperframe;
  if (!(parm.parm.capture.capability & V4L2_CAP_TIMEPERFRAME) || interval.numerator == 0 ||
      interval.denominator == 0) {
    throw util::InputError(settings_.source.empty() ? settings_.device : settings_.source,
                           settings_.key("rate_hz"), settings_.device + " cannot set its frame rate");
  }
  negotiated_.rate_hz = static_cast<double>(interval.denominator) / interval.numerator;
  if (std::abs(negotiated_.rate_hz - settings_.rate_hz) > 0.01 * settings_.rate_hz) {
    throw util::InputError(
        settings_.source.empty() ? settings_.device : settings_.source, settings_.key("rate_hz"),
        std::to_string(settings_.rate_hz) + " Hz is not a rate of " + settings_.device + " at " +
            std::to_string(settings_.width_px) + " x " + std::to_string(settings_.height_px) +
            " (it offers " + std::to_string(negotiated_.rate_hz) + " Hz instead)");
  }
}

void V4l2Camera::set_controls() {
  const std::string source = settings_.source.empty() ? settings_.device : settings_.source;
  for (const auto& setting : settings_.controls) {
    const std::string key = settings_.key("controls." + setting.key);
    v4l2_queryctrl query{};
    query.id = setting.id;
    if (xioctl(VIDIOC_QUERYCTRL, &query) < 0) {
      if (errno == EINVAL) throw util::InputError(source, key, settings_.device + " has no such control");
      fail_unusable("VIDIOC_QUERYCTRL " + setting.key, errno);
    }
    if (query.flags & (V4L2_CTRL_FLAG_DISABLED | V4L2_CTRL_FLAG_READ_ONLY)) {
      throw util::InputError(source, key, settings_.device + " does not let it be set");
    }
    if (setting.value < query.minimum || setting.value > query.maximum) {
      // Drivers clamp an integer out of range silently: refused here instead, with the range.
      throw util::InputError(source, key,
                             std::to_string(setting.value) + " is outside the range of " + settings_.device +
                                 ", [" + std::to_string(query.minimum) + ", " +
                                 std::to_string(query.maximum) + "]");
    }
    v4l2_control control{};
    control.id = setting.id;
    control.value = setting.value;
    if (xioctl(VIDIOC_S_CTRL, &control) < 0) {
      if (errno == EINVAL || errno == ERANGE || errno == EACCES) {
        throw util::InputError(
            source, key,
            settings_.device + " refuses " + std::to_string(setting.value) + ": " + reason(errno));
      }
      fail_unusable("VIDIOC_S_CTRL " + setting.key, errno);
    }
    v4l2_control readback{};
    readback.id = setting.id;
    if (xioctl(VIDIOC_G_CTRL, &readback) < 0) fail_unusable("VIDIOC_G_CTRL " + setting.key, errno);
    if (readback.value != setting.value) {
      throw util::InputError(source, key,
                             settings_.device + " set " + std::to_string(readback.value) + " instead of " +
                                 std::to_string(setting.value));
    }
  }
}

void V4l2Camera::map_buffers() {
  v4l2_requestbuffers request{};
  request.count = static_cast<__u32>(settings_.buffer_count);
  request.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  request.memory = V4L2_MEMORY_MMAP;
  if (xioctl(VIDIOC_REQBUFS, &request) < 0) fail_unusable("VIDIOC_REQBUFS", errno);
  if (request.count < 2) {
    fail_streaming("VIDIOC_REQBUFS gave " + std::to_string(request.count) + " buffers, at least 2 needed",
                   ENOMEM);
  }
  buffers_.resize(request.count);
  negotiated_.buffer_count = static_cast<int>(request.count);
  for (std::uint32_t index = 0; index < request.count; ++index) {
    v4l2_buffer buffer{};
    buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buffer.memory = V4L2_MEMORY_MMAP;
    buffer.index = index;
    if (xioctl(VIDIOC_QUERYBUF, &buffer) < 0) fail_streaming("VIDIOC_QUERYBUF", errno);
    if (buffer.length < static_cast<std::uint32_t>(negotiated_.image_bytes)) {
      fail_streaming("buffer " + std::to_string(index) + " is smaller than an image", EINVAL);
    }
    void* start = io_.mmap(buffer.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, buffer.m.offset);
    if (start == MAP_FAILED) fail_streaming("mmap of buffer " + std::to_string(index), errno);
    buffers_[index] = {start, buffer.length};
  }
  for (std::uint32_t index = 0; index < request.count; ++index) {
    v4l2_buffer buffer{};
    buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buffer.memory = V4L2_MEMORY_MMAP;
    buffer.index = index;
    if (xioctl(VIDIOC_QBUF, &buffer) < 0) fail_streaming("VIDIOC_QBUF", errno);
  }
}

void V4l2Camera::start() {
  if (streaming_) return;
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (xioctl(VIDIOC_STREAMON, &type) < 0) {
    if (errno == EBUSY || errno == ENOSPC) fail_unusable("VIDIOC_STREAMON", errno);
    fail_streaming("VIDIOC_STREAMON", errno);
  }
  streaming_ = true;
  last_sequence_.reset();
}

void V4l2Camera::stop() {
  if (!streaming_) return;
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  xioctl(VIDIOC_STREAMOFF, &type);
  streaming_ = false;
  // STREAMOFF returned every buffer to the application: queue them again for the next start().
  for (std::uint32_t index = 0; index < buffers_.size(); ++index) {
    v4l2_buffer buffer{};
    buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buffer.memory = V4L2_MEMORY_MMAP;
    buffer.index = index;
    if (xioctl(VIDIOC_QBUF, &buffer) < 0) fail_streaming("VIDIOC_QBUF after VIDIOC_STREAMOFF", errno);
  }
}

std::optional<Frame> V4l2Camera::next(int timeout_ms) {
  if (!streaming_) throw std::logic_error("V4l2Camera::next before start()");
  const std::int64_t deadline_ns =
      io_.clock_ns(CLOCK_MONOTONIC) + static_cast<std::int64_t>(timeout_ms) * 1000000;
  while (true) {
    const std::int64_t left_ns = deadline_ns - io_.clock_ns(CLOCK_MONOTONIC);
    if (left_ns <= 0) break;
    short revents = 0;
    const int ready = io_.poll(fd_, POLLIN, &revents, static_cast<int>((left_ns + 999999) / 1000000));
    if (ready < 0) {
      if (errno == EINTR) continue;
      fail_streaming("poll", errno);
    }
    if (ready == 0) break;
    if (revents & (POLLERR | POLLHUP | POLLNVAL)) fail_streaming("poll", (revents & POLLHUP) ? ENODEV : EIO);
    v4l2_buffer buffer{};
    buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    buffer.memory = V4L2_MEMORY_MMAP;
    if (xioctl(VIDIOC_DQBUF, &buffer) < 0) {
      if (errno == EAGAIN) continue;  // woken without a buffer
      fail_streaming("VIDIOC_DQBUF", errno);
    }
    if (buffer.index >= buffers_.size()) fail_streaming("VIDIOC_DQBUF returned an unknown buffer", EINVAL);
    // The offset of the clocks, read between two monotonic readings (their mean is its instant).
    const std::int64_t before_ns = io_.clock_ns(CLOCK_MONOTONIC);
    const std::int64_t realtime_ns = io_.clock_ns(CLOCK_REALTIME);
    const std::int64_t after_ns = io_.clock_ns(CLOCK_MONOTONIC);
    const std::int64_t offset_ns = realtime_ns - (before_ns + (after_ns - before_ns) / 2);
    std::int64_t monotonic_ns = before_ns;
    if ((buffer.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK) == V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC) {
      monotonic_ns = static_cast<std::int64_t>(buffer.timestamp.tv_sec) * 1000000000LL +
                     static_cast<std::int64_t>(buffer.timestamp.tv_usec) * 1000LL;
    } else {
      ++stats_.unstamped_frames;
    }
    if (last_sequence_ && buffer.sequence > *last_sequence_ + 1) {
      stats_.dropped_frames += buffer.sequence - *last_sequence_ - 1;
    }
    last_sequence_ = buffer.sequence;
    const bool corrupt = (buffer.flags & V4L2_BUF_FLAG_ERROR) ||
                         buffer.bytesused < static_cast<std::uint32_t>(negotiated_.bytes_per_line *
                                                                           (negotiated_.height_px - 1) +
                                                                       negotiated_.width_px * 2);
    std::optional<Frame> frame;
    if (corrupt) {
      ++stats_.corrupt_frames;
    } else {
      frame = copy_out(buffer.index, buffer.sequence, monotonic_ns);
      frame->stamp_ns = monotonic_ns + offset_ns;
    }
    if (xioctl(VIDIOC_QBUF, &buffer) < 0) fail_streaming("VIDIOC_QBUF", errno);
    if (frame) {
      ++stats_.frames;
      return frame;
    }
  }
  ++stats_.timeouts;
  return std::nullopt;
}

Frame V4l2Camera::copy_out(std::uint32_t index, std::uint32_t sequence, std::int64_t monotonic_ns) {
  Frame frame;
  frame.width_px = negotiated_.width_px;
  frame.height_px = negotiated_.height_px;
  frame.sequence = sequence;
  frame.monotonic_ns = monotonic_ns;
  const std::size_t row_bytes = static_cast<std::size_t>(negotiated_.width_px) * 2;
  frame.yuyv.resize(row_bytes * static_cast<std::size_t>(negotiated_.height_px));
  const auto* source = static_cast<const std::uint8_t*>(buffers_[index].start);
  if (static_cast<std::size_t>(negotiated_.bytes_per_line) == row_bytes) {
    std::memcpy(frame.yuyv.data(), source, frame.yuyv.size());
  } else {
    for (int row = 0; row < negotiated_.height_px; ++row) {
      std::memcpy(frame.yuyv.data() + row * row_bytes, source + row * negotiated_.bytes_per_line, row_bytes);
    }
  }
  return frame;
}

void V4l2Camera::release() {
  if (fd_ < 0) return;
  if (streaming_) {
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    xioctl(VIDIOC_STREAMOFF, &type);
    streaming_ = false;
  }
  for (auto& buffer : buffers_) {
    if (buffer.start != nullptr) io_.munmap(buffer.start, buffer.length);
  }
  if (!buffers_.empty()) {
    v4l2_requestbuffers request{};
    request.count = 0;
    request.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    request.memory = V4L2_MEMORY_MMAP;
    xioctl(VIDIOC_REQBUFS, &request);
  }
  buffers_.clear();
  io_.close(fd_);
  fd_ = -1;
}

}  // namespace naoloop::v4l2
