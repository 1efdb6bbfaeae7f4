# Layering checks on the build itself. The robot side links no solver: the link line of
# naoloop-sensing names no Ceres library.
if(CMAKE_GENERATOR MATCHES "Makefiles")
  add_test(NAME Structure.SensingLinksNoCeres
           COMMAND ${CMAKE_COMMAND}
                   -DLINK_FILE=${CMAKE_BINARY_DIR}/services/sensing/CMakeFiles/naoloop-sensing.dir/link.txt
                   -DFORBIDDEN=ceres -P ${CMAKE_CURRENT_SOURCE_DIR}/check_link_line.cmake)
  set_tests_properties(Structure.SensingLinksNoCeres PROPERTIES LABELS unit)
endif()
