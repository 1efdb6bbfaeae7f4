# Robot model from URDF, templated forward kinematics (double and ceres::Jet), stance IK.
find_package(PkgConfig REQUIRED)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)  # urdfdom's XML parser (liburdfdom-dev needs it)
naoloop_library(naoloop_kinematics
  SOURCES robot_model.cpp nao_model.cpp stance_ik.cpp
  PUBLIC_LIBS Eigen3::Eigen naoloop_robot
  PRIVATE_LIBS urdfdom::urdfdom_model PkgConfig::TINYXML naoloop_config naoloop_util)
