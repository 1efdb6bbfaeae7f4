// Calibration outputs that teams load directly.
//
//   calibrated URDF       the input URDF with <calibration rising="dq"/> on every calibrated joint
//                         (true = measured + rising, robot_calibration's convention; LHipYawPitch and
//                         RHipYawPitch both get the shared HipYawPitch offset) and the camera
//                         corrections folded into the fixed head -> camera joints' rpy.
//   jointCalibration.cfg  B-Human format, offsets in degrees. B-Human subtracts the offset from the
//                         sensor reading (angle = sensor - offset), so offset = -dq.
//   cameraCalibration.cfg B-Human format: cameraRotationCorrections upper/lower {x, y, z} (this
//                         project's convention: R = Rz(z) Ry(y) Rx(x) after the nominal camera
//                         rotation) and bodyRotationCorrection {x, y} = -(ImuRoll, ImuPitch).
//   calibration.yaml      every parameter with estimate and standard deviation, the verdict and
//                         the residual statistics.
//   result JSON           everything in CalibrationResult (what `naoloop solve --json` writes).
#pragma once

#include <string>

#include "calibration/core/calibrator.h"
#include "platform/kinematics/nao_model.h"

namespace naoloop::calibration {

std::string calibrated_urdf(const kinematics::NaoModel& model, const CalibrationResult& result);
std::string bhuman_joint_calibration(const CalibrationResult& result);
std::string bhuman_camera_calibration(const CalibrationResult& result);
std::string calibration_yaml(const CalibrationResult& result);
std::string result_json(const CalibrationResult& result);  // pretty printed

struct ExportPaths {
  std::string urdf, joint_cfg, camera_cfg, yaml;
};
// Writes nao_calibrated.urdf, jointCalibration.cfg, cameraCalibration.cfg and calibration.yaml into
// `directory` (created if needed). Throws std::runtime_error when a file cannot be written.
ExportPaths write_exports(const std::string& directory, const kinematics::NaoModel& model,
                          const CalibrationResult& result);

}  // namespace naoloop::calibration
