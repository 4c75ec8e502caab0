# find_package(OpenImageIO) with Debian 12's config mended: it lists
# /usr/include/opencv4 among its include directories without depending on
# OpenCV, so the include paths that do not exist are dropped. Used by the
# project and by tests/fuzz.
find_package(OpenImageIO REQUIRED)
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(_oiio_kept "")
foreach(_dir IN LISTS _oiio_inc)
  if(EXISTS "${_dir}")
    list(APPEND _oiio_kept "${_dir}")
  endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_kept}")
