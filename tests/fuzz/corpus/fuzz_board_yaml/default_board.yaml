# The calibration marker: a checkerboard lying flat on the ground in front of the feet.
#
# Frame: the feet frame (B-Human's robot frame on the template): origin on the ground midway between
# the two feet, x forward, y to the robot's left, z up. Lengths in millimetres.
#
# Inner corners (the points the calibration observes) have ids row by row: row 0 is the row farthest
# from the robot (largest x), and inside a row ids run from the robot's left (+y) to its right (-y).
# For the default board: id 0 = (700, 100), id 1 = (700, 0), id 2 = (700, -100), ..., id 8 = (500, -100).
squares_x: 4            # squares along the feet frame's x axis
squares_y: 4            # squares along the feet frame's y axis
square_size_mm: 100.0
center_x_mm: 600.0      # board centre in the feet frame
center_y_mm: 0.0
yaw_deg: 0.0            # rotation of the board about z (0: rows parallel to y)
# Colours as RGB 0..255. The far-left square (largest x, largest y) has colour_a.
# Optional `style`: colour (default, the colours below) or black_white (colour_a black, colour_b white).
style: colour
colour_a_rgb: [245, 130, 20]   # orange
colour_b_rgb: [30, 70, 200]    # blue
carpet_rgb: [40, 140, 50]      # field-green carpet around the board
