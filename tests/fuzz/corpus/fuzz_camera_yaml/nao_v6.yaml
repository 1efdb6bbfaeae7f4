# NAO V6 camera intrinsics, OpenCV pinhole + distortion conventions (k1, k2, p1, p2, k3).
# Given for the reference resolution; for another resolution fx, fy, cx, cy scale with the width
# and height ratios (distortion coefficients are resolution independent).
# Pixel centre convention: OpenCV's (integer coordinates at pixel centres).
reference_width_px: 640
reference_height_px: 480
top:
  fx_px: 598.0
  fy_px: 598.0
  cx_px: 320.0
  cy_px: 240.0
  distortion: [0.03, -0.06, 0.0, 0.0, 0.0]
bottom:
  fx_px: 598.0
  fy_px: 598.0
  cx_px: 320.0
  cy_px: 240.0
  distortion: [0.03, -0.06, 0.0, 0.0, 0.0]
