find_package(GTest REQUIRED)
include(GoogleTest)

# marionette_add_gtest(NAME SOURCES a.cpp ... LIBS lib ... [ENVIRONMENT VAR=value]
#                      [PROPERTIES name value ...])
# One GoogleTest executable: linked with gtest_main, the shared helpers of tests/support
# on its include path, and every TEST registered with CTest on its own (with the given test
# properties, e.g. fixtures). The course data's location comes at run time, in
# $MARIONETTE_COURSE_DATA (test_support.hpp), not compiled in: the objects are then the
# same in every checkout, and ccache shares them.
function(marionette_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;ENVIRONMENT;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  # One more variable (the render tests' ASAN_OPTIONS under the sanitizers, io_tests' export
  # folder) goes in through ENVIRONMENT_MODIFICATION (VAR=set:value): gtest_discover_tests
  # flattens list-valued properties, so it cannot be a second entry of ENVIRONMENT.
  set(more_environment "")
  if(T_ENVIRONMENT)
    list(LENGTH T_ENVIRONMENT count)
    if(count GREATER 1)
      message(FATAL_ERROR "marionette_add_gtest(${name}): ENVIRONMENT takes one VAR=value")
    endif()
    string(FIND "${T_ENVIRONMENT}" "=" equals)
    string(SUBSTRING "${T_ENVIRONMENT}" 0 ${equals} variable)
    math(EXPR after "${equals} + 1")
    string(SUBSTRING "${T_ENVIRONMENT}" ${after} -1 value)
    set(more_environment ENVIRONMENT_MODIFICATION "${variable}=set:${value}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "MARIONETTE_COURSE_DATA=${MARIONETTE_COURSE_DATA}"
                                  ${more_environment} ${T_PROPERTIES})
endfunction()

# marionette_add_shell_test(NAME SCRIPT [ENV VAR=value ...]): a bash test of the real
# binary, sourcing tests/lib.sh for its checks.
# A script that needs the course models calls `needs_course_data` (lib.sh), which skips it
# (exit 77) when they are missing.
function(marionette_add_shell_test name script)
  cmake_parse_arguments(T "" "" "ENV" ${ARGN})
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -E env MARIONETTE=$<TARGET_FILE:marionette> COURSE=${MARIONETTE_COURSE_DATA}
            TEST_LIB=${PROJECT_SOURCE_DIR}/tests/lib.sh ${T_ENV}
            bash ${script})
  set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
endfunction()

# The course models (data/README.md): this one test fails, saying where they should be and
# where to read about them, when they are missing; the tests that read them are skipped then,
# instead of each failing with "cannot open file".
add_test(NAME course_data COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/course_data_test.sh ${MARIONETTE_COURSE_DATA})

# One folder of tests per area of the tree. The renderer's and the viewer's need the GUI
# layers (MARIONETTE_GUI=ON, the default).
add_subdirectory(core)
add_subdirectory(anim)
add_subdirectory(cli)
add_subdirectory(skinning)
add_subdirectory(weights)
add_subdirectory(deformers)
add_subdirectory(meshik)
add_subdirectory(fuzz)
add_subdirectory(scenes)
add_subdirectory(ik)
add_subdirectory(io)
if(MARIONETTE_GUI)
  add_subdirectory(render)
  add_subdirectory(app)
endif()
add_subdirectory(layering)
