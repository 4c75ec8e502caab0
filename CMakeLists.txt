# gspm — photon mapping with a gradient-space-projection final gather.
cmake_minimum_required(VERSION 3.25)
project(gspm VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GSPM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GSPM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GSPM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)

# Every dependency comes from a Debian 12 package.
find_package(embree 3 REQUIRED)
find_package(glm REQUIRED)
find_package(nanoflann REQUIRED)          # its config says 1.4.2 for the 1.4.3 package
find_package(OpenImageIO REQUIRED)
# Debian 12's OpenImageIO config lists /usr/include/opencv4 among its include
# directories without depending on OpenCV; drop include paths that do not exist.
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(_oiio_kept "")
foreach(_dir IN LISTS _oiio_inc)
  if(EXISTS "${_dir}")
    list(APPEND _oiio_kept "${_dir}")
  endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_kept}")
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(CLI11 REQUIRED)

include(cmake/Warnings.cmake)

add_subdirectory(engine)
add_subdirectory(gather)
add_subdirectory(photon)
add_subdirectory(verify)
add_subdirectory(apps)

if(GSPM_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(GSPM_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
