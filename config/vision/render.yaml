# Appearance of rendered marker images (common/calibration/vision/renderer.h). A range [min, max] is drawn
# uniformly once per frame from the frame's seed; a single number fixes the value.
exposure: [0.8, 1.2]               # linear-light gain
white_balance_jitter: 0.08         # red and blue gains drawn from [1 - j, 1 + j]
saturation: [0.75, 1.0]            # board colours pulled towards grey (1: as in the board file)
illumination_gradient: [0.0, 0.15] # brightness change from image centre to corner (fraction)
vignetting: [0.0, 0.3]             # brightness lost at the image corners (fraction)
blur_sigma_px: [0.35, 0.8]         # Gaussian lens blur in px at 640 px width (scales with width)
read_noise_dn: [1.0, 2.5]          # Gaussian sensor noise sigma, 8-bit DN
shot_noise_dn2_per_dn: 0.015       # signal-dependent noise variance, DN^2 per DN
gamma: 2.2                         # encoding gamma; 1 gives linear output
yuv422: true                       # pass through YUYV (chroma shared by pixel pairs), as the NAO delivers
random_occluder_probability: 0.0   # chance of one random occluder over the board
carpet_radius_m: 6.0               # carpet around the marker origin; beyond it, the background
background_rgb: [175, 175, 170]    # above the horizon and beyond the carpet
