# The field feature benchmark: the detector on rendered field images against their truth (no DDS).
naoloop_library(naoloop_feature_bench
  SOURCES feature_judge.cpp feature_bench.cpp
  PUBLIC_LIBS naoloop_field_features naoloop_field_render naoloop_percepts naoloop_field naoloop_kinematics
              nlohmann_json::nlohmann_json)
