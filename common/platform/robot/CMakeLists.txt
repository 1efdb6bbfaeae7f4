naoloop_library(naoloop_robot SOURCES nao_joints.cpp)
