# Recording: MCAP writing, reading, verification and recovery (plain, no DDS), and the DDS side
# that records and replays the project's topics as raw CDR (sources in common/platform/dds/raw_*).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(ISAL REQUIRED IMPORTED_TARGET libisal)  # ISA-L's CRC-32: several times zlib's speed
find_package(ZLIB REQUIRED)

# The IDL text, embedded at build time for the schemas recordings carry.
file(GLOB NAOLOOP_IDL_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/idl/*.idl)
set(embedded_idl ${CMAKE_CURRENT_BINARY_DIR}/embedded_idl.cpp)
add_custom_command(
    OUTPUT ${embedded_idl}
    COMMAND ${CMAKE_COMMAND} -DIDL_DIR=${CMAKE_SOURCE_DIR}/idl -DOUTPUT=${embedded_idl}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_idl.cmake
    DEPENDS ${NAOLOOP_IDL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_idl.cmake
    COMMENT "embedding idl/*.idl"
    VERBATIM)

naoloop_library(naoloop_recording
  SOURCES mcap_format.cpp chunk_group.cpp file_sink.cpp mcap_writer.cpp chunk_pipeline.cpp zstd_chunk_compressor.cpp chunk_buffer.cpp mcap_reader.cpp idl_schema.cpp ${embedded_idl}
  PRIVATE_LIBS PkgConfig::ZSTD PkgConfig::ISAL ZLIB::ZLIB)

naoloop_library(naoloop_dds_raw
  SOURCES ${CMAKE_SOURCE_DIR}/common/platform/dds/raw_topics.cpp ${CMAKE_SOURCE_DIR}/common/platform/dds/raw_recorder.cpp
          ${CMAKE_SOURCE_DIR}/common/platform/dds/raw_replayer.cpp
  PUBLIC_LIBS naoloop_dds naoloop_recording naoloop_foxglove)
