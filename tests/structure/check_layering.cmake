# cmake -DFOLDER=<dir> -P check_layering.cmake
# The layering rule a folder's README states, checked on the folder's sources. The README holds one
# line
#   Checked by the build: must not include `ceres/`, `DDS`, ...
# whose backticked entries are include prefixes (what follows `#include "` or `#include <`), or the
# name of a group:
#   DDS      Fast DDS, Fast CDR, the generated IDL types and common/platform/dds
#   MuJoCo   mujoco/
#   OpenCV   opencv2/
#   Ceres    ceres/
# Every .h and .cpp below FOLDER is read; an include matching an entry fails the check with the
# file, the line and the rule.
if(NOT IS_DIRECTORY "${FOLDER}")
  message(FATAL_ERROR "no folder ${FOLDER}")
endif()
set(readme "${FOLDER}/README.md")
if(NOT EXISTS "${readme}")
  message(FATAL_ERROR "${FOLDER} has no README.md")
endif()
file(STRINGS "${readme}" rule_lines REGEX "^Checked by the build: must not include ")
list(LENGTH rule_lines count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "${readme}: ${count} lines 'Checked by the build: must not include ...' (one expected)")
endif()
string(REGEX MATCHALL "`[^`]+`" entries "${rule_lines}")
if(NOT entries)
  message(FATAL_ERROR "${readme}: the rule names nothing in backticks")
endif()
set(prefixes "")
foreach(entry ${entries})
  string(REPLACE "`" "" entry "${entry}")
  if(entry STREQUAL "DDS")
    list(APPEND prefixes fastdds/ fastrtps/ fastcdr/ platform/dds/ calibration.h calibrationPubSubTypes.h
         camera.h cameraPubSubTypes.h marker.h markerPubSubTypes.h motion.h motionPubSubTypes.h
         robot_state.h robot_statePubSubTypes.h team.h teamPubSubTypes.h localization.h
         localizationPubSubTypes.h)
  elseif(entry STREQUAL "MuJoCo")
    list(APPEND prefixes mujoco/)
  elseif(entry STREQUAL "OpenCV")
    list(APPEND prefixes opencv2/)
  elseif(entry STREQUAL "Ceres")
    list(APPEND prefixes ceres/)
  else()
    list(APPEND prefixes "${entry}")
  endif()
endforeach()
file(GLOB_RECURSE sources "${FOLDER}/*.h" "${FOLDER}/*.cpp")
set(violations "")
foreach(source ${sources})
  file(STRINGS "${source}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
  foreach(line ${includes})
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]*)[>\"].*$" "\\1" included "${line}")
    foreach(prefix ${prefixes})
      string(LENGTH "${prefix}" n)
      string(SUBSTRING "${included}" 0 ${n} head)
      if(head STREQUAL prefix)
        file(RELATIVE_PATH rel "${FOLDER}" "${source}")
        string(APPEND violations "\n  ${rel}: #include ${included} (rule: ${prefix})")
      endif()
    endforeach()
  endforeach()
endforeach()
if(violations)
  message(FATAL_ERROR "${FOLDER} breaks the rule of its README:${violations}")
endif()
list(LENGTH sources n_sources)
message(STATUS "${FOLDER}: ${n_sources} files, none includes ${prefixes}")
