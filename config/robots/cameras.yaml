# The NAO V6's two cameras through V4L2 (naoloop-sensing --cameras v4l2; common/robot_io/v4l2/camera_settings.h).
# Images are YUYV (2 bytes a pixel) at 640 x 480 or 1280 x 960. Each value is checked against the
# device's own range when the camera opens; a value it refuses stops the service with exit 2.
# Controls: auto_exposure and auto_white_balance (true/false) are set first; exposure_100us
# (V4L2_CID_EXPOSURE_ABSOLUTE, in 100 us) needs auto_exposure: false, white_balance_temperature_k
# needs auto_white_balance: false. Also: gain, brightness, contrast, saturation, hue, sharpness.
top:
  device: /dev/video-top
  width_px: 640
  height_px: 480
  rate_hz: 30
  buffers: 4
  timeout_ms: 1000
  controls:
    auto_exposure: false
    exposure_100us: 100
    gain: 32
    auto_white_balance: false
    white_balance_temperature_k: 4500
bottom:
  device: /dev/video-bottom
  width_px: 640
  height_px: 480
  rate_hz: 30
  buffers: 4
  timeout_ms: 1000
  controls:
    auto_exposure: false
    exposure_100us: 100
    gain: 32
    auto_white_balance: false
    white_balance_temperature_k: 4500
