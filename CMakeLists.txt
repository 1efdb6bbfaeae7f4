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

find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

# Where the installed-or-source-tree configuration lives; tools find it at run time through this path.
set(NAOLOOP_CONFIG_DIR ${CMAKE_SOURCE_DIR}/config)

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(services)

enable_testing()
add_subdirectory(tests)
