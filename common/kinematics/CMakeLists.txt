# Robot model from URDF, templated forward kinematics (double and ceres::Jet), stance IK.
find_package(tinyxml2 REQUIRED)  # comes with libfastrtps-dev (libtinyxml2-dev)
naoloop_library(naoloop_kinematics
  SOURCES robot_model.cpp nao_model.cpp stance_ik.cpp
  PUBLIC_LIBS Eigen3::Eigen naoloop_robot
  PRIVATE_LIBS urdfdom::urdfdom_model tinyxml2::tinyxml2 naoloop_util)
