# shipsim_lcm_java_jar(<dir>): with a JDK and Debian's lcm.jar (liblcm-java) present, builds
# <build>/lcmtypes/shipsim_types.jar from every <dir>/*.lcm (lcm-gen -j, javac), the jar that lets
# lcm-spy decode our messages (scripts/lcm-spy). Without them it only says so: the jar is optional.
# Sets SHIPSIM_TYPES_JAR in the parent scope ("" when skipped).
function(shipsim_lcm_java_jar dir)
  set(SHIPSIM_TYPES_JAR "" PARENT_SCOPE)
  find_package(Java 11 COMPONENTS Development QUIET)
  find_file(SHIPSIM_LCM_JAR lcm.jar PATHS /usr/share/java NO_DEFAULT_PATH)
  if(NOT Java_JAVAC_EXECUTABLE OR NOT Java_JAR_EXECUTABLE OR NOT SHIPSIM_LCM_JAR)
    message(STATUS "shipsim_types.jar for lcm-spy: skipped (needs a JDK and liblcm-java)")
    return()
  endif()
  file(GLOB lcm_files CONFIGURE_DEPENDS "${dir}/*.lcm")
  set(work "${CMAKE_BINARY_DIR}/lcmgen-java")
  set(jar "${CMAKE_BINARY_DIR}/lcmtypes/shipsim_types.jar")
  set(sources "")
  foreach(f IN LISTS lcm_files)
    shipsim_lcm_struct_of("${f}" pkg name)
    list(APPEND sources "${work}/src/${pkg}/${name}.java")
  endforeach()
  add_custom_command(OUTPUT "${jar}"
    COMMAND ${CMAKE_COMMAND} -E rm -rf "${work}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${work}/src" "${work}/classes"
      "${CMAKE_BINARY_DIR}/lcmtypes"
    COMMAND ${LCM_GEN_EXECUTABLE} -j --jpath "${work}/src" ${lcm_files}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -encoding UTF-8 -cp "${SHIPSIM_LCM_JAR}"
      -d "${work}/classes" ${sources}
    COMMAND ${Java_JAR_EXECUTABLE} cf "${jar}" -C "${work}/classes" .
    DEPENDS ${lcm_files}
    COMMENT "lcm-gen -j + javac: shipsim_types.jar"
    VERBATIM)
  add_custom_target(shipsim_types_jar ALL DEPENDS "${jar}")
  message(STATUS "shipsim_types.jar for lcm-spy: ${jar}")
  set(SHIPSIM_TYPES_JAR "${jar}" PARENT_SCOPE)
endfunction()
