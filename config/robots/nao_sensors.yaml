# NAO V6 sensor model for the physics simulation (common/motion/physics/sensor_model.h).
#
#  encoder: 12-bit magnetic encoder on each joint's output (2 pi / 4096 = 0.088 deg per count),
#    plus Gaussian noise before the quantisation.
#  gyro / accelerometer: the torso inertial board, white Gaussian noise per axis.
#  angle_filter: AngleX / AngleY as a complementary filter of the gyro (integrated as Euler-angle rates)
#    and the accelerometer's gravity direction, with this time constant: the gyro carries what is faster,
#    the accelerometer what is slower.
#  fsr: per-sensor Gaussian noise (kg); readings never go below 0.
encoder:
  noise_rad: 0.0005
  bits: 12
gyro:
  noise_rad_s: 0.005
accelerometer:
  noise_m_s2: 0.05
angle_filter:
  time_constant_s: 0.5
fsr:
  noise_kg: 0.005
