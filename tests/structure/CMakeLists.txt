# Layering checks on the build itself. The robot side links no solver and no test double: the
# link line of naoloop-sensing names no Ceres library and no fakes library.
if(CMAKE_GENERATOR MATCHES "Makefiles")
  add_test(NAME Structure.SensingLinksNoCeres
           COMMAND ${CMAKE_COMMAND}
                   -DLINK_FILE=${CMAKE_BINARY_DIR}/services/robot/sensing/CMakeFiles/naoloop-sensing.dir/link.txt
                   -DFORBIDDEN=ceres -P ${CMAKE_CURRENT_SOURCE_DIR}/check_link_line.cmake)
  set_tests_properties(Structure.SensingLinksNoCeres PROPERTIES LABELS unit)
  # Nor a test double: the fakes (common/robot_io/fakes, naoloop_sensing_fakes) stay out of the robot binary.
  add_test(NAME Structure.SensingLinksNoFakes
           COMMAND ${CMAKE_COMMAND}
                   -DLINK_FILE=${CMAKE_BINARY_DIR}/services/robot/sensing/CMakeFiles/naoloop-sensing.dir/link.txt
                   -DFORBIDDEN=fakes -P ${CMAKE_CURRENT_SOURCE_DIR}/check_link_line.cmake)
  set_tests_properties(Structure.SensingLinksNoFakes PROPERTIES LABELS unit)
endif()

# Tests carry every label they are declared with (spl_tests: unit spl), so ctest -L / -LE select by
# any of them.
add_test(NAME Structure.TestsCarryEveryLabel
         COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DLABEL=spl
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_labels.cmake)
set_tests_properties(Structure.TestsCarryEveryLabel PROPERTIES LABELS unit)
