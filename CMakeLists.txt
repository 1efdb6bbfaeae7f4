# naoloop: automatic joint and camera calibration for NAO robots, as Fast DDS services.
cmake_minimum_required(VERSION 3.22)
project(naoloop VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Warnings for the project's own code only (generated IDL code is compiled without them).
set(NAOLOOP_WARNINGS -Wall -Wextra -Wpedantic)

# Sanitized builds (see tests/fuzz/README.md). NAOLOOP_SANITIZE compiles everything with
# AddressSanitizer and UndefinedBehaviorSanitizer; NAOLOOP_FUZZ adds libFuzzer's coverage
# instrumentation and the fuzz targets of tests/fuzz (clang only).
option(NAOLOOP_SANITIZE "build with -fsanitize=address,undefined" OFF)
option(NAOLOOP_FUZZ "build the libFuzzer targets in tests/fuzz (clang only; implies NAOLOOP_SANITIZE)" OFF)
if(NAOLOOP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "NAOLOOP_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++), not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  set(NAOLOOP_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(NAOLOOP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
                      -O1 -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
# The strict image decoder (common/calibration/vision/image_decode.h) calls libjpeg and libpng itself: OpenCV's
# imdecode hides their warnings and returns a truncated JPEG as a whole image.
find_package(JPEG REQUIRED)
find_package(PNG REQUIRED)
find_package(urdfdom REQUIRED)
find_package(mujoco 2.2 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# naoloop view's Foxglove WebSocket server: Boost.Beast and Boost.Asio, header-only.
find_package(Boost 1.74 REQUIRED)
find_package(GTest REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# Where the installed-or-source-tree configuration lives; tools find it at run time through this path.
set(NAOLOOP_CONFIG_DIR ${CMAKE_SOURCE_DIR}/config)

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(services)

enable_testing()
add_subdirectory(tests)
