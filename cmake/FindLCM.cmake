# FindLCM: LCM 1.3.x as Debian ships it.
# Debian's lcm.pc requires glib's -dev package (not pulled in by liblcm-dev) and there is no
# lcmConfig.cmake, so we look for the header, library and lcm-gen directly
# (see docs/references/lcm.md §1.1).
# Provides: LCM_FOUND, LCM_VERSION, LCM_GEN_EXECUTABLE, imported target LCM::lcm.
find_path(LCM_INCLUDE_DIR NAMES lcm/lcm-cpp.hpp)
find_library(LCM_LIBRARY NAMES lcm)
find_program(LCM_GEN_EXECUTABLE NAMES lcm-gen)

if(LCM_INCLUDE_DIR AND EXISTS "${LCM_INCLUDE_DIR}/lcm/lcm.h")
  file(STRINGS "${LCM_INCLUDE_DIR}/lcm/lcm.h" _lcm_ver REGEX "^#define LCM_(MAJOR|MINOR|MICRO)_VERSION")
  string(REGEX REPLACE ".*LCM_MAJOR_VERSION ([0-9]+).*" "\\1" _maj "${_lcm_ver}")
  string(REGEX REPLACE ".*LCM_MINOR_VERSION ([0-9]+).*" "\\1" _min "${_lcm_ver}")
  string(REGEX REPLACE ".*LCM_MICRO_VERSION ([0-9]+).*" "\\1" _mic "${_lcm_ver}")
  set(LCM_VERSION "${_maj}.${_min}.${_mic}")
endif()

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(LCM
  REQUIRED_VARS LCM_LIBRARY LCM_INCLUDE_DIR LCM_GEN_EXECUTABLE
  VERSION_VAR LCM_VERSION)

if(LCM_FOUND AND NOT TARGET LCM::lcm)
  add_library(LCM::lcm UNKNOWN IMPORTED)
  set_target_properties(LCM::lcm PROPERTIES
    IMPORTED_LOCATION "${LCM_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${LCM_INCLUDE_DIR}")
endif()
mark_as_advanced(LCM_INCLUDE_DIR LCM_LIBRARY LCM_GEN_EXECUTABLE)
