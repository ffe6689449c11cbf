# The SDK: header-only, what a plugin builds against (installed for
# out-of-tree plugins). Plain data and interfaces; no rendering code.
add_library(vermeer_sdk INTERFACE)
add_library(vermeer::sdk ALIAS vermeer_sdk)
target_include_directories(vermeer_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vermeer_sdk INTERFACE glm::glm)
target_compile_features(vermeer_sdk INTERFACE cxx_std_20)

# The scene description headers (include/vermeer/description/) are part of
# the SDK target: the language produces that data, the kernel consumes it.

# The image-file module: the only code that links OpenImageIO, loaded at
# run time (see image_io/image_io_abi.h for why).
add_library(vermeer_image_io MODULE image_io/oiio_image_io.cpp)
# libpng (which OpenImageIO reads PNG with) for palette indices (height fields);
# the kernel writes PNG with it too (kernel/src/png_writer.hpp).
find_package(PNG REQUIRED)
target_link_libraries(vermeer_image_io PRIVATE OpenImageIO::OpenImageIO PNG::PNG)
set_target_properties(vermeer_image_io PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
vermeer_warnings(vermeer_image_io)
install(TARGETS vermeer_image_io LIBRARY DESTINATION "${VERMEER_IMAGE_IO_INSTALL_DIR}")

# The kernel library: plugin loading, scene building, Embree, rendering,
# image output. Sources are listed in kernel/src/CMakeLists.txt.
add_subdirectory(src)

# Installing the SDK: headers, the vermeer::sdk target and the
# vermeer_add_plugin helper, for plugins built outside this tree with
#   find_package(vermeer) + vermeer_add_plugin(<name> SOURCES <file>)
include(CMakePackageConfigHelpers)
set_target_properties(vermeer_sdk PROPERTIES EXPORT_NAME sdk)
install(TARGETS vermeer_sdk EXPORT vermeerTargets)
install(DIRECTORY include/vermeer DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
set(VERMEER_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/vermeer")
install(EXPORT vermeerTargets NAMESPACE vermeer:: DESTINATION "${VERMEER_CMAKE_INSTALL_DIR}")
configure_package_config_file("${PROJECT_SOURCE_DIR}/cmake/vermeerConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/vermeerConfig.cmake"
  INSTALL_DESTINATION "${VERMEER_CMAKE_INSTALL_DIR}"
  PATH_VARS VERMEER_PLUGIN_INSTALL_DIR)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/vermeerConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/vermeerConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/vermeerConfigVersion.cmake"
              "${PROJECT_SOURCE_DIR}/cmake/VermeerPlugin.cmake"
        DESTINATION "${VERMEER_CMAKE_INSTALL_DIR}")
