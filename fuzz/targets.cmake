# Reads fuzz/targets.txt into MARIONETTE_FUZZ_READERS and, for each reader R, R_ext (the
# extension of the course files its replay also reads; "-" for none).
set(_fuzz_list ${PROJECT_SOURCE_DIR}/fuzz/targets.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_fuzz_list})
file(STRINGS ${_fuzz_list} _fuzz_lines REGEX "^[a-z]")
set(MARIONETTE_FUZZ_READERS)
foreach(_line IN LISTS _fuzz_lines)
  if(NOT _line MATCHES "^([a-z0-9_]+)[ \t]+([a-z0-9-]+)[ \t]*$")
    message(FATAL_ERROR "fuzz/targets.txt: '${_line}' is not READER COURSE_EXT")
  endif()
  list(APPEND MARIONETTE_FUZZ_READERS ${CMAKE_MATCH_1})
  set(${CMAKE_MATCH_1}_ext ${CMAKE_MATCH_2})
endforeach()
