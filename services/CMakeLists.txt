add_subdirectory(sensing)
add_subdirectory(marker_detection)
add_subdirectory(station)
add_subdirectory(calibration_solver)
foreach(dir stability_control team_coordination)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(naoloop)

# The main job (`naoloop demo`: a full calibration of a simulated robot over DDS) and the processes it
# starts. `deploy/setup.sh demo` builds only this; the test command builds everything.
add_custom_target(naoloop_main_job)
add_dependencies(naoloop_main_job naoloop naoloop-sensing naoloop-marker-detection naoloop-calibration-solver)
