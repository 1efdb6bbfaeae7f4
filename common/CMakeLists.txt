# Plain libraries: the algorithms know nothing of DDS (only dds/ does).
# Helper to declare a project library with the project's warnings.
function(naoloop_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR}/common)
  target_compile_options(${name} PRIVATE ${NAOLOOP_WARNINGS})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_LIBS} PRIVATE ${ARG_PRIVATE_LIBS})
endfunction()

add_subdirectory(util)
add_subdirectory(config)
add_subdirectory(robot)
add_subdirectory(dds)
add_subdirectory(offsets)
# --- calibration core (kinematics, camera, calibration) ---
foreach(dir kinematics camera calibration_data calibration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# --- vision (board, rendering, detection) ---
foreach(dir vision)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# --- wire conversions (IDL types <-> domain types) ---
add_subdirectory(wire)
# --- simulated robot (the test rig behind the sensing service's sim backend) ---
add_subdirectory(sim)
# --- calibration poses: pose files, planning, observability ---
add_subdirectory(planning)
# --- calibration report (HTML page and PNG figures) ---
add_subdirectory(report)
# --- recording (MCAP writer/reader; raw DDS recorder and replayer) ---
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/recording/CMakeLists.txt)
  add_subdirectory(recording)
endif()
# --- motion: physics-simulated NAO, walking engine, balance controllers ---
foreach(dir physics walk stability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# --- team coordination: assignment, the league's protocols, the team simulation ---
foreach(dir team spl team_sim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
# --- the real robot and the team's network: stability experiments, LoLA, V4L2 cameras, DDS Security ---
foreach(dir stability_experiments lola v4l2 security)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
