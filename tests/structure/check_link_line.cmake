# cmake -DLINK_FILE=<.../link.txt> -DFORBIDDEN=<word> -P check_link_line.cmake
# Fails if the link line names a library containing FORBIDDEN (case-insensitive).
if(NOT EXISTS ${LINK_FILE})
  message(FATAL_ERROR "no link line at ${LINK_FILE} (build the target first)")
endif()
file(READ ${LINK_FILE} line)
string(TOLOWER "${line}" line)
string(REGEX MATCHALL "[^ ]*${FORBIDDEN}[^ ]*" found "${line}")
if(found)
  message(FATAL_ERROR "${LINK_FILE} links ${found}")
endif()
message(STATUS "${LINK_FILE}: no ${FORBIDDEN}")
