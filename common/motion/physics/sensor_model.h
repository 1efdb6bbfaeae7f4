// What the NAO's own sensors make of the simulated state: encoder noise and quantisation, gyro and
// accelerometer noise, AngleX/AngleY (torso_angle_filter.h), FSR noise, motor current from the servo
// torque and a first-order motor temperature. One generator (std::mt19937_64, seeded) draws every
// noise sample in a fixed order, so a seed and a command sequence give the same frames bit for bit.
//
//   encoder  = round((q + n) / step) * step,  step = 2 pi / 2^bits,  n ~ N(0, encoder_noise)
//   current  = |tau| / torque_per_ampere
//   dT/dt    = (ambient + rise * current^2 - T) / time_constant
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "motion/physics/frames.h"
#include "motion/physics/sensor_parameters.h"
#include "motion/physics/servo_parameters.h"
#include "motion/physics/torso_angle_filter.h"

namespace naoloop::physics {

struct TrueReadings {  // the simulated state as exact numbers
  JointArray position_rad{};
  JointArray torque_nm{};
  JointArray stiffness{};
  std::array<double, 3> gyro_rad_s{};
  std::array<double, 3> accel_m_s2{};
  std::array<double, 8> fsr_kg{};
};

class SensorModel {
 public:
  SensorModel(SensorParameters sensors, ServoParameters servo, bool noise);

  // Restarts the noise from `seed`, the motors at ambient temperature and the angle filter at rest.
  SensorFrame reset(std::uint64_t seed, const TrueReadings& readings);
  // The frame after one more cycle of dt_s.
  SensorFrame update(const TrueReadings& readings, double dt_s);

 private:
  SensorFrame measure(const TrueReadings& readings, double dt_s, bool first);
  double noise(double sigma);

  SensorParameters sensors_;
  ServoParameters servo_;
  bool noise_;
  std::mt19937_64 generator_;
  TorsoAngleFilter filter_;
  JointArray temperature_c_{};
};

}  // namespace naoloop::physics
