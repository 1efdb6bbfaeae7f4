# V4L2 capture of the NAO V6 cameras (no DDS): the system calls behind DeviceIo, the capture code,
# the settings file (the fake UVC camera of the tests: ../fakes).
naoloop_library(naoloop_v4l2
  SOURCES libc_device_io.cpp controls.cpp camera_settings.cpp capture.cpp
  PUBLIC_LIBS naoloop_config naoloop_util)
