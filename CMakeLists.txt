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
include(cmake/OpenImageIO.cmake)          # with Debian 12's config mended
find_package(TBB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(assimp 5 REQUIRED)           # PLY and glTF meshes (engine/assimp_mesh.cpp)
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

# imported-files.txt: every file an imported target points at. These are the
# files the packages' generated *Targets-*.cmake check exist at configure time
# (Debian's OpenImageIO config checks /usr/bin/iconvert, from a package its -dev
# package does not depend on); .ci/check-packages maps each to the Debian
# package that owns it and fails if setup.sh's list does not pull that package in.
# Kept last so the GTest and benchmark targets are included.
get_directory_property(_gspm_imported IMPORTED_TARGETS)
set(_gspm_imported_files "")
foreach(_target IN LISTS _gspm_imported)
  foreach(_prop IN ITEMS IMPORTED_LOCATION IMPORTED_LOCATION_NONE IMPORTED_LOCATION_RELEASE
                         IMPORTED_LOCATION_RELWITHDEBINFO IMPORTED_LOCATION_DEBUG
                         IMPORTED_LOCATION_NOCONFIG IMPORTED_IMPLIB)
    get_target_property(_file ${_target} ${_prop})
    if(_file)
      list(APPEND _gspm_imported_files "${_file}")
    endif()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES _gspm_imported_files)
list(SORT _gspm_imported_files)
list(JOIN _gspm_imported_files "\n" _gspm_imported_text)
file(WRITE "${CMAKE_BINARY_DIR}/imported-files.txt" "${_gspm_imported_text}\n")
