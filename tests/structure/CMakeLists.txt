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

# The layering rule each folder's README states ("Checked by the build: must not include ..."),
# one test per folder; every folder of common/ and services/ that builds a library or a program
# states one.
file(GLOB_RECURSE naoloop_folder_cmakelists RELATIVE ${CMAKE_SOURCE_DIR}
     ${CMAKE_SOURCE_DIR}/common/*/CMakeLists.txt ${CMAKE_SOURCE_DIR}/services/*/CMakeLists.txt)
set(naoloop_unstated_folders "")
foreach(cmakelists ${naoloop_folder_cmakelists})
  get_filename_component(folder ${cmakelists} DIRECTORY)
  file(GLOB folder_sources ${CMAKE_SOURCE_DIR}/${folder}/*.cpp ${CMAKE_SOURCE_DIR}/${folder}/*.h)
  if(NOT folder_sources)
    continue()  # a system's folder: it only adds its libraries' folders
  endif()
  set(readme ${CMAKE_SOURCE_DIR}/${folder}/README.md)
  set(stated "")
  if(EXISTS ${readme})
    file(STRINGS ${readme} stated REGEX "^Checked by the build: must not include ")
  endif()
  if(NOT stated)
    # A folder of a folder whose README states the rule (services/naoloop/<system>) is covered by it:
    # check_layering.cmake reads the sources below its folder.
    set(parent ${folder})
    set(covered FALSE)
    while(NOT covered AND parent MATCHES "/")
      get_filename_component(parent ${parent} DIRECTORY)
      if(EXISTS ${CMAKE_SOURCE_DIR}/${parent}/README.md)
        file(STRINGS ${CMAKE_SOURCE_DIR}/${parent}/README.md parent_stated REGEX "^Checked by the build: must not include ")
        if(parent_stated)
          set(covered TRUE)
        endif()
      endif()
    endwhile()
    if(NOT covered)
      list(APPEND naoloop_unstated_folders ${folder})
    endif()
    continue()
  endif()
  string(REPLACE "/" "." test_name ${folder})
  add_test(NAME Structure.Layering.${test_name}
           COMMAND ${CMAKE_COMMAND} -DFOLDER=${CMAKE_SOURCE_DIR}/${folder} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
  set_tests_properties(Structure.Layering.${test_name} PROPERTIES LABELS unit)
endforeach()
string(REPLACE ";" " " naoloop_unstated_folders "${naoloop_unstated_folders}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/check_every_folder_states.cmake
     "if(NOT \"${naoloop_unstated_folders}\" STREQUAL \"\")\n  message(FATAL_ERROR \"folders whose README.md states no 'Checked by the build: must not include' line: ${naoloop_unstated_folders}\")\nendif()\n")
add_test(NAME Structure.EveryLibraryFolderStatesItsLayering
         COMMAND ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_BINARY_DIR}/check_every_folder_states.cmake)
set_tests_properties(Structure.EveryLibraryFolderStatesItsLayering PROPERTIES LABELS unit)
# The check itself finds a forbidden include (a fixture folder that breaks its README's rule).
add_test(NAME Structure.LayeringCheckFindsAForbiddenInclude
         COMMAND ${CMAKE_COMMAND} -DFOLDER=${CMAKE_CURRENT_SOURCE_DIR}/layering_fixture
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
set_tests_properties(Structure.LayeringCheckFindsAForbiddenInclude PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "breaks_the_rule.h: #include platform/dds/messages.h")

# Namespaces match folders (common/<system>/<folder>: naoloop::<folder>; core: naoloop::<system>).
add_test(NAME Structure.NamespacesMatchFolders
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_namespaces.cmake)
set_tests_properties(Structure.NamespacesMatchFolders PROPERTIES LABELS unit)
