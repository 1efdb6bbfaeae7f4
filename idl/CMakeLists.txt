# The wire contract: fastddsgen generates C++ types and TopicDataTypes from each IDL at build time,
# into the build tree (never committed).
set(NAOLOOP_IDL_FILES robot_state camera marker calibration)
foreach(name motion team localization)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
    list(APPEND NAOLOOP_IDL_FILES ${name})
  endif()
endforeach()
set(NAOLOOP_IDL_GEN_DIR ${CMAKE_BINARY_DIR}/idl_gen)
file(MAKE_DIRECTORY ${NAOLOOP_IDL_GEN_DIR})

# One fastddsgen run generates every file: the IDL files include each other, and separate runs in a
# parallel build could rewrite a header another compile is reading.
set(generated_sources)
set(generated_outputs)
set(idl_paths)
foreach(name ${NAOLOOP_IDL_FILES})
  list(APPEND idl_paths ${CMAKE_CURRENT_SOURCE_DIR}/${name}.idl)
  list(APPEND generated_outputs
       ${NAOLOOP_IDL_GEN_DIR}/${name}.h ${NAOLOOP_IDL_GEN_DIR}/${name}.cxx
       ${NAOLOOP_IDL_GEN_DIR}/${name}PubSubTypes.h ${NAOLOOP_IDL_GEN_DIR}/${name}PubSubTypes.cxx)
  list(APPEND generated_sources ${NAOLOOP_IDL_GEN_DIR}/${name}.cxx ${NAOLOOP_IDL_GEN_DIR}/${name}PubSubTypes.cxx)
endforeach()
add_custom_command(
    OUTPUT ${generated_outputs}
    # fastddsgen keeps intermediate files in Java's temporary directory (/tmp by default): a private
    # one keeps two builds on one machine from reading each other's.
    COMMAND ${CMAKE_COMMAND} -E make_directory ${NAOLOOP_IDL_GEN_DIR}/tmp
    COMMAND ${CMAKE_COMMAND} -E env JAVA_TOOL_OPTIONS=-Djava.io.tmpdir=${NAOLOOP_IDL_GEN_DIR}/tmp
            ${FASTDDSGEN} -replace -d ${NAOLOOP_IDL_GEN_DIR} -I ${CMAKE_CURRENT_SOURCE_DIR} ${idl_paths}
    DEPENDS ${idl_paths}
    COMMENT "fastddsgen ${NAOLOOP_IDL_FILES}"
    VERBATIM)

add_library(naoloop_idl STATIC ${generated_sources})
target_include_directories(naoloop_idl SYSTEM PUBLIC ${NAOLOOP_IDL_GEN_DIR})
target_link_libraries(naoloop_idl PUBLIC fastrtps fastcdr)
set_target_properties(naoloop_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The IDL text itself, for recorders that store the schema beside the data.
target_compile_definitions(naoloop_idl PUBLIC NAOLOOP_IDL_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
