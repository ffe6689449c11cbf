# An out-of-tree Vermeer plugin, built against an installed Vermeer:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<vermeer prefix>
#   cmake --build build
#   VERMEER_PLUGIN_PATH=$PWD/build vermeer +Isphereflake.pov
cmake_minimum_required(VERSION 3.25)
project(sphereflake LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(vermeer 0.1 REQUIRED)
vermeer_add_plugin(sphereflake SOURCES sphereflake.cpp)
