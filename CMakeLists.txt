cmake_minimum_required(VERSION 3.25)
project(vermeer VERSION 0.1.0 LANGUAGES CXX)

# Release unless told otherwise: a renderer built without optimisation is
# not the product anyone measures.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(VERMEER_BUILD_TESTS "Build the test suite" ON)
option(VERMEER_BUILD_BENCHMARKS "Build the benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(VermeerDependencies)
include(VermeerWarnings)
include(VermeerSanitizers)

# Plugins land in one folder of the build tree, beside the executable's
# default search path, so a build runs without installing.
set(VERMEER_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/plugins")
set(VERMEER_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/vermeer/plugins")
file(RELATIVE_PATH VERMEER_PLUGIN_DIR_FROM_BIN "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${VERMEER_PLUGIN_INSTALL_DIR}")
set(VERMEER_IMAGE_IO_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/vermeer")
file(RELATIVE_PATH VERMEER_IMAGE_IO_FROM_BIN "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${VERMEER_IMAGE_IO_INSTALL_DIR}/vermeer_image_io.so")
file(RELATIVE_PATH VERMEER_MPI_FROM_BIN "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${VERMEER_IMAGE_IO_INSTALL_DIR}/vermeer_mpi.so")
include(VermeerPlugin)

add_subdirectory(kernel)
add_subdirectory(lang)
add_subdirectory(plugins)
add_subdirectory(cli)

if(VERMEER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VERMEER_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
