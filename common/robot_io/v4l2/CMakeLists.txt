# V4L2 capture of the NAO V6 cameras (no DDS): the system calls behind DeviceIo, the capture code,
# the settings file, and a fake UVC camera for tests.
naoloop_library(naoloop_v4l2
  SOURCES libc_device_io.cpp controls.cpp camera_settings.cpp capture.cpp fake_uvc_camera.cpp
  PUBLIC_LIBS naoloop_config naoloop_util)
