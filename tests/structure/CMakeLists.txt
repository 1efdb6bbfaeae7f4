# Layering checks on the build itself. The robot side links no solver: the link line of
# naoloop-sensing (and of the simulated robot's tests) names no Ceres library.
if(CMAKE_GENERATOR MATCHES "Makefiles")
  foreach(target_dir services/sensing/CMakeFiles/naoloop-sensing.dir tests/sim/CMakeFiles/sim_tests.dir)
    get_filename_component(name ${target_dir} NAME_WE)
    add_test(NAME Structure.${name}LinksNoCeres
             COMMAND ${CMAKE_COMMAND} -DLINK_FILE=${CMAKE_BINARY_DIR}/${target_dir}/link.txt -DFORBIDDEN=ceres
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/check_link_line.cmake)
    set_tests_properties(Structure.${name}LinksNoCeres PROPERTIES LABELS unit)
  endforeach()
endif()
