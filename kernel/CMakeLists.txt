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

# The kernel library: plugin loading, scene building, Embree, rendering,
# image output. Sources are listed in kernel/src/CMakeLists.txt.
add_subdirectory(src)
