// The fake UVC camera keeps the kernel's V4L2 rules, checked with raw ioctls: what the capture code
// is tested against must refuse what a real driver refuses.
#include "robot_io/fakes/fake_uvc_camera.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/videodev2.h>
#include <sys/mman.h>

#include <cerrno>

namespace naoloop::v4l2 {
namespace {

using fakes::FakeCameraSpec;
using fakes::FakeControl;
using fakes::FakeUvcCamera;

const char* kPath = "/dev/video-top";

struct Opened {
  FakeUvcCamera fake;
  int fd = -1;
  Opened() {
    fake.add_device(kPath);
    fd = fake.open(kPath, O_RDWR | O_NONBLOCK);
  }
  // The ioctl's errno, 0 on success.
  template <typename T>
  int call(unsigned long request, T& arg) {
    return fake.ioctl(fd, request, &arg) == 0 ? 0 : errno;
  }
  v4l2_buffer buffer(std::uint32_t index) {
    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    b.index = index;
    return b;
  }
  int request_buffers(std::uint32_t count, std::uint32_t memory = V4L2_MEMORY_MMAP) {
    v4l2_requestbuffers r{};
    r.count = count;
    r.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    r.memory = memory;
    return call(VIDIOC_REQBUFS, r);
  }
};

TEST(FakeUvcCamera, AdjustsFormatsAsUvcvideoDoes) {
  Opened d;
  v4l2_format f{};
  f.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  f.fmt.pix.width = 1200;
  f.fmt.pix.height = 900;
  f.fmt.pix.pixelformat = V4L2_PIX_FMT_MJPEG;
  ASSERT_EQ(d.call(VIDIOC_TRY_FMT, f), 0);
  EXPECT_EQ(f.fmt.pix.pixelformat, static_cast<__u32>(V4L2_PIX_FMT_YUYV));
  EXPECT_EQ(f.fmt.pix.width, 1280u);  // the nearest size by uvcvideo's rule
  EXPECT_EQ(f.fmt.pix.height, 960u);
  EXPECT_EQ(f.fmt.pix.sizeimage, 1280u * 960u * 2u);
  f.type = V4L2_BUF_TYPE_VIDEO_OUTPUT;
  EXPECT_EQ(d.call(VIDIOC_S_FMT, f), EINVAL);
  v4l2_streamparm p{};
  p.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  p.parm.capture.timeperframe = {1, 25};
  ASSERT_EQ(d.call(VIDIOC_S_PARM, p), 0);
  EXPECT_EQ(p.parm.capture.timeperframe.denominator, 30u);  // 25 Hz is nearest to 30 Hz
  EXPECT_TRUE(p.parm.capture.capability & V4L2_CAP_TIMEPERFRAME);
}

TEST(FakeUvcCamera, KeepsTheBufferQueueRules) {
  Opened d;
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  EXPECT_EQ(d.call(VIDIOC_STREAMON, type), EINVAL);  // no buffers yet
  EXPECT_EQ(d.request_buffers(4, V4L2_MEMORY_USERPTR), EINVAL);
  ASSERT_EQ(d.request_buffers(1), 0);  // raised to the minimum of 2
  v4l2_format f{};
  f.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  EXPECT_EQ(d.call(VIDIOC_S_FMT, f), EBUSY);  // buffers allocated
  auto b = d.buffer(2);
  EXPECT_EQ(d.call(VIDIOC_QUERYBUF, b), EINVAL);
  b = d.buffer(0);
  ASSERT_EQ(d.call(VIDIOC_QUERYBUF, b), 0);
  EXPECT_EQ(d.fake.mmap(b.length, PROT_READ, MAP_SHARED, d.fd, b.m.offset + 4096), MAP_FAILED);
  void* mapped = d.fake.mmap(b.length, PROT_READ | PROT_WRITE, MAP_SHARED, d.fd, b.m.offset);
  ASSERT_NE(mapped, MAP_FAILED);
  b = d.buffer(0);
  ASSERT_EQ(d.call(VIDIOC_QBUF, b), 0);
  b = d.buffer(0);
  EXPECT_EQ(d.call(VIDIOC_QBUF, b), EINVAL);  // already queued
  b = d.buffer(0);
  EXPECT_EQ(d.call(VIDIOC_DQBUF, b), EINVAL);  // not streaming
  ASSERT_EQ(d.call(VIDIOC_STREAMON, type), 0);
  EXPECT_EQ(d.request_buffers(4), EBUSY);  // streaming
  b = d.buffer(0);
  EXPECT_EQ(d.call(VIDIOC_DQBUF, b), EAGAIN);  // O_NONBLOCK, nothing captured yet
  short revents = 0;
  ASSERT_EQ(d.fake.poll(d.fd, POLLIN, &revents, 1000), 1);
  EXPECT_TRUE(revents & POLLIN);
  b = d.buffer(0);
  ASSERT_EQ(d.call(VIDIOC_DQBUF, b), 0);
  EXPECT_EQ(b.index, 0u);
  EXPECT_EQ(b.sequence, 0u);
  EXPECT_EQ(b.flags & V4L2_BUF_FLAG_TIMESTAMP_MASK, static_cast<__u32>(V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC));
  EXPECT_EQ(static_cast<const std::uint8_t*>(mapped)[0], 235);  // the white bar's Y
  ASSERT_EQ(d.fake.poll(d.fd, POLLIN, &revents, 1000), 1);      // nothing queued: an error
  EXPECT_TRUE(revents & POLLERR);
  b = d.buffer(1);
  ASSERT_EQ(d.call(VIDIOC_QBUF, b), 0);
  ASSERT_EQ(d.call(VIDIOC_STREAMOFF, type), 0);
  b = d.buffer(1);
  ASSERT_EQ(d.call(VIDIOC_QBUF, b), 0);  // STREAMOFF gave buffer 1 back
  ASSERT_EQ(d.call(VIDIOC_STREAMOFF, type), 0);
  EXPECT_EQ(d.request_buffers(0), EBUSY);  // buffer 0 still mapped
  ASSERT_EQ(d.fake.munmap(mapped, b.length), 0);
  EXPECT_EQ(d.request_buffers(0), 0);
}

TEST(FakeUvcCamera, ClampsIntegerControlsAndRefusesInvalidMenuEntries) {
  Opened d;
  v4l2_control c{V4L2_CID_GAIN, 5000};
  ASSERT_EQ(d.call(VIDIOC_S_CTRL, c), 0);
  v4l2_control read{V4L2_CID_GAIN, 0};
  ASSERT_EQ(d.call(VIDIOC_G_CTRL, read), 0);
  EXPECT_EQ(read.value, 1023);
  c = {V4L2_CID_EXPOSURE_AUTO, V4L2_EXPOSURE_AUTO};  // UVC offers manual and aperture priority only
  EXPECT_EQ(d.call(VIDIOC_S_CTRL, c), EINVAL);
  c = {V4L2_CID_FOCUS_ABSOLUTE, 1};
  EXPECT_EQ(d.call(VIDIOC_S_CTRL, c), EINVAL);
  v4l2_queryctrl q{};
  q.id = V4L2_CID_EXPOSURE_ABSOLUTE;
  ASSERT_EQ(d.call(VIDIOC_QUERYCTRL, q), 0);
  EXPECT_TRUE(q.flags & V4L2_CTRL_FLAG_INACTIVE);  // auto exposure is on by default
}

TEST(FakeUvcCamera, RefusesAWritableMappingOfAReadOnlyDescriptor) {
  FakeUvcCamera fake;
  fake.add_device(kPath);
  const int fd = fake.open(kPath, O_RDONLY);
  ASSERT_GE(fd, 0);
  v4l2_requestbuffers r{};
  r.count = 2;
  r.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  r.memory = V4L2_MEMORY_MMAP;
  ASSERT_EQ(fake.ioctl(fd, VIDIOC_REQBUFS, &r), 0);
  v4l2_buffer b{};
  b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  b.memory = V4L2_MEMORY_MMAP;
  ASSERT_EQ(fake.ioctl(fd, VIDIOC_QUERYBUF, &b), 0);
  EXPECT_EQ(fake.mmap(b.length, PROT_READ | PROT_WRITE, MAP_SHARED, fd, b.m.offset), MAP_FAILED);
  EXPECT_EQ(errno, EACCES);
  void* mapped = fake.mmap(b.length, PROT_READ, MAP_SHARED, fd, b.m.offset);
  ASSERT_NE(mapped, MAP_FAILED);
  EXPECT_EQ(fake.munmap(mapped, b.length), 0);
}

TEST(FakeUvcCamera, RefusesWhatIsNotAV4l2Device) {
  FakeUvcCamera fake;
  EXPECT_EQ(fake.open("/dev/video9", O_RDWR), -1);
  EXPECT_EQ(errno, ENOENT);
  fake.add_non_v4l2("/dev/null");
  const int fd = fake.open("/dev/null", O_RDWR);
  ASSERT_GE(fd, 0);
  v4l2_capability caps{};
  EXPECT_EQ(fake.ioctl(fd, VIDIOC_QUERYCAP, &caps), -1);
  EXPECT_EQ(errno, ENOTTY);
  EXPECT_EQ(fake.close(fd), 0);
  EXPECT_EQ(fake.close(fd), -1);
  EXPECT_EQ(errno, EBADF);
}

}  // namespace
}  // namespace naoloop::v4l2
