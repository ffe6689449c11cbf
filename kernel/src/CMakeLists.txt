file(GLOB VERMEER_KERNEL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(vermeer_kernel ${VERMEER_KERNEL_SOURCES})
add_library(vermeer::kernel ALIAS vermeer_kernel)
target_include_directories(vermeer_kernel PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/../include"
                                          PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(vermeer_kernel
  PUBLIC vermeer::sdk
  PRIVATE embree TBB::tbb PNG::PNG ${CMAKE_DL_LIBS} Threads::Threads)
add_dependencies(vermeer_kernel vermeer_image_io)
# Where an installed vermeer looks for its plugins: relative to its own
# folder (so an install can be moved or made with --prefix), and at the
# configured prefix.
target_compile_definitions(vermeer_kernel PRIVATE
  VERMEER_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_PREFIX}/${VERMEER_PLUGIN_INSTALL_DIR}"
  VERMEER_PLUGIN_DIR_FROM_BIN="${VERMEER_PLUGIN_DIR_FROM_BIN}"
  VERMEER_IMAGE_IO_FROM_BIN="${VERMEER_IMAGE_IO_FROM_BIN}"
  VERMEER_IMAGE_IO_BUILD_PATH="$<TARGET_FILE:vermeer_image_io>")
vermeer_warnings(vermeer_kernel)
