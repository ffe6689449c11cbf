# Every dependency is a Debian 12 package found through its own CMake package.
find_package(Threads REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(pegtl 3.2 CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(OpenImageIO CONFIG REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)

# Debian 12's OpenImageIO package names OpenCV's include folder on its
# target although OpenImageIO's headers never include OpenCV; configuring
# then fails unless libopencv-dev is installed. Drop that one entry.
foreach(_oiio_target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if(TARGET ${_oiio_target})
    foreach(_property INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
      get_target_property(_dirs ${_oiio_target} ${_property})
      if(_dirs)
        list(FILTER _dirs EXCLUDE REGEX "opencv")
        set_target_properties(${_oiio_target} PROPERTIES ${_property} "${_dirs}")
      endif()
    endforeach()
  endif()
endforeach()

if(VERMEER_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(VERMEER_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
