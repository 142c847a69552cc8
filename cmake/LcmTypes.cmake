# shipsim_lcm_types(<target> <dir>): one add_custom_command per .lcm file (one struct per file),
# generating <build>/lcmgen/<package>/<struct>.hpp with `lcm-gen -x`, so touching one .lcm regenerates
# one header. <target> is an INTERFACE library with the generated include dir and LCM::lcm.
# shipsim_lcm_struct_of(<file.lcm> <pkg var> <name var>): the package and the struct a .lcm declares
# (one struct per file).
function(shipsim_lcm_struct_of f pkg_var name_var)
  file(READ "${f}" text)
  string(REGEX REPLACE "//[^\n]*" "" text "${text}")
  string(REGEX MATCH "package[ \t\r\n]+([A-Za-z0-9_]+)" _ "${text}")
  set(pkg "${CMAKE_MATCH_1}")
  string(REGEX MATCH "struct[ \t\r\n]+([A-Za-z0-9_]+)" _ "${text}")
  set(name "${CMAKE_MATCH_1}")
  if(NOT pkg OR NOT name)
    message(FATAL_ERROR "${f}: expected one 'package' and one 'struct' declaration")
  endif()
  set(${pkg_var} "${pkg}" PARENT_SCOPE)
  set(${name_var} "${name}" PARENT_SCOPE)
endfunction()

function(shipsim_lcm_types target dir)
  file(GLOB lcm_files CONFIGURE_DEPENDS "${dir}/*.lcm")
  set(gen_dir "${CMAKE_BINARY_DIR}/lcmgen")
  set(headers "")
  foreach(f IN LISTS lcm_files)
    shipsim_lcm_struct_of("${f}" pkg name)
    set(out "${gen_dir}/${pkg}/${name}.hpp")
    add_custom_command(OUTPUT "${out}"
      COMMAND ${LCM_GEN_EXECUTABLE} -x --cpp-hpath "${gen_dir}" "${f}"
      DEPENDS "${f}"
      COMMENT "lcm-gen ${name}"
      VERBATIM)
    list(APPEND headers "${out}")
  endforeach()
  add_custom_target(${target}_gen DEPENDS ${headers})
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_gen)
  target_include_directories(${target} SYSTEM INTERFACE "${gen_dir}")
  target_link_libraries(${target} INTERFACE LCM::lcm)
endfunction()
