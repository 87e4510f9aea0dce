find_package(GTest REQUIRED)
include(GoogleTest)

# marionette_add_gtest(NAME SOURCES a.cpp ... LIBS lib ... [ENVIRONMENT VAR=value ...]
#                      [PROPERTIES name value ...])
# One GoogleTest executable: linked with gtest_main, the shared helpers of tests/support
# on its include path, the course data's location compiled in, and every TEST registered
# with CTest on its own (with the given test properties, e.g. fixtures).
function(marionette_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;ENVIRONMENT;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE MARIONETTE_COURSE_DATA="${MARIONETTE_COURSE_DATA}")
  set(properties ${T_PROPERTIES})
  if(T_ENVIRONMENT)
    list(APPEND properties ENVIRONMENT "${T_ENVIRONMENT}")
  endif()
  if(properties)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

# marionette_add_shell_test(NAME SCRIPT [ENV VAR=value ...]): a bash test of the real
# binary, sourcing tests/lib.sh for its checks.
function(marionette_add_shell_test name script)
  cmake_parse_arguments(T "" "" "ENV" ${ARGN})
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -E env MARIONETTE=$<TARGET_FILE:marionette> COURSE=${MARIONETTE_COURSE_DATA}
            TEST_LIB=${PROJECT_SOURCE_DIR}/tests/lib.sh ${T_ENV}
            bash ${script})
endfunction()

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
