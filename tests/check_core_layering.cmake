# The layering of core/ (core/CMakeLists.txt states it): a file of a wing includes
# Pendular headers only from its own wing or the wings below it, every "pendular/..."
# header it names exists in some wing, and no core file includes a plugin.
#
#   cmake -DCORE_DIR=core "-DWINGS=foundation;engine;output_state;configuration;running"
#         -P tests/check_core_layering.cmake
#
# Prints every offending include (file:line, the header, the wings) and fails if any.
if(NOT CORE_DIR OR NOT WINGS)
  message(FATAL_ERROR "check_core_layering: pass -DCORE_DIR=<core folder> and -DWINGS=<wings, bottom first>")
endif()

# Where each header lives: header path below pendular/ -> wing index.
set(index 0)
foreach(wing IN LISTS WINGS)
  if(NOT IS_DIRECTORY "${CORE_DIR}/${wing}/pendular")
    message(FATAL_ERROR "check_core_layering: ${CORE_DIR}/${wing}/pendular is not a folder")
  endif()
  file(GLOB_RECURSE headers RELATIVE "${CORE_DIR}/${wing}" "${CORE_DIR}/${wing}/pendular/*.hpp")
  foreach(h IN LISTS headers)
    string(MAKE_C_IDENTIFIER "${h}" key)
    if(DEFINED wing_of_${key})
      message(FATAL_ERROR "check_core_layering: ${h} is in two wings")
    endif()
    set(wing_of_${key} ${index})
  endforeach()
  math(EXPR index "${index} + 1")
endforeach()

# Sources and headers directly in core/ (outside any wing) are not allowed either.
file(GLOB strays "${CORE_DIR}/*.cpp" "${CORE_DIR}/*.hpp")
set(problems "")
foreach(f IN LISTS strays)
  string(APPEND problems "  ${f}: outside every wing of ${CORE_DIR}\n")
endforeach()

set(checked 0)
set(index 0)
foreach(wing IN LISTS WINGS)
  file(GLOB_RECURSE files "${CORE_DIR}/${wing}/*.cpp" "${CORE_DIR}/${wing}/*.hpp")
  foreach(f IN LISTS files)
    math(EXPR checked "${checked} + 1")
    file(STRINGS "${f}" lines)
    set(n 0)
    foreach(line IN LISTS lines)
      math(EXPR n "${n} + 1")
      if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*[\"<]([^\">]+)[\">]")
        set(inc "${CMAKE_MATCH_1}")
        if(inc MATCHES "^(plugins|pendular_plugins)/" OR inc MATCHES "^pendular/plugins/")
          string(APPEND problems "  ${f}:${n}: includes the plugin header ${inc}: the core never names a plugin\n")
        elseif(inc MATCHES "^pendular/")
          string(MAKE_C_IDENTIFIER "${inc}" key)
          if(NOT DEFINED wing_of_${key})
            string(APPEND problems "  ${f}:${n}: includes ${inc}, which no wing holds\n")
          elseif(wing_of_${key} GREATER index)
            list(GET WINGS ${wing_of_${key}} upper)
            string(APPEND problems "  ${f}:${n}: a file of '${wing}' includes ${inc} of the higher wing '${upper}'\n")
          endif()
        endif()
      endif()
    endforeach()
  endforeach()
  math(EXPR index "${index} + 1")
endforeach()

if(checked EQUAL 0)
  message(FATAL_ERROR "check_core_layering: no files found under ${CORE_DIR}")
endif()
if(problems)
  message(FATAL_ERROR "check_core_layering: the layering of ${CORE_DIR} (${WINGS}) is broken:\n${problems}")
endif()
message(STATUS "check_core_layering: ${checked} files in ${CORE_DIR}, every include runs down or sideways")
