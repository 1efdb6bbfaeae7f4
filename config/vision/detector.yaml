# Marker detector thresholds (common/calibration/vision/detector.h). Absent fields keep the built-in defaults,
# which are the values below. Contrasts are in the units of the image projection (8-bit DN).
min_contrast: 12.0         # smallest light-dark difference of a corner
min_snr: 6.0               # corner contrast / image noise sigma, at least
max_misfit: 0.045          # corner model misfit (worst window sector) per unit of contrast: floor ...
misfit_ratio: 3.0          # ... or this many times the board's median misfit ...
max_misfit_cap: 0.15       # ... but never more than this
max_misfit_noise: 2.5      # plus this many noise sigmas
min_contrast_ratio: 0.6    # each corner's contrast against the board's median
max_grid_error: 0.12       # RMS distance to the best homography grid, per unit of corner spacing
orientation_margin: 0.2    # lead the chosen corner order needs over the next (image-up score)
refine_blur_px: 0.8        # Gaussian blur before the sub-pixel corner fit
try_luminance: true        # try luminance when the colour projection finds nothing
max_candidates: 400
max_seeds: 60
