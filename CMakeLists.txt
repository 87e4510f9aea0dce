cmake_minimum_required(VERSION 3.20)
project(marionette VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(MARIONETTE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MARIONETTE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(MARIONETTE_GUI "Build the renderer and the viewer (needs GL, EGL, GLFW, ImGui)" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(MARIONETTE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # The sanitizers' reports need file:line, not variables: line tables only (instead of
  # RelWithDebInfo's full -g) compile and link the whole suite noticeably faster in CI.
  add_compile_options($<$<CXX_COMPILER_ID:Clang>:-gline-tables-only> $<$<CXX_COMPILER_ID:GNU>:-g1>)
endif()
if(MARIONETTE_FUZZ)
  # Coverage feedback for libFuzzer from every library the fuzz targets (fuzz/) link.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 CONFIG QUIET)
find_package(Threads REQUIRED)

# Where the course's sample characters live: data/course, a link to the workspace's copy
# beside the repository (data/README.md). The tests read them from here.
set(MARIONETTE_COURSE_DATA "${CMAKE_SOURCE_DIR}/data/course" CACHE PATH "Course sample models (data/README.md)")
if(NOT EXISTS "${MARIONETTE_COURSE_DATA}/Model1.skel")
  message(WARNING "The course models are not in ${MARIONETTE_COURSE_DATA} (see data/README.md): "
                  "the course_data test will fail and the tests that read them are skipped. "
                  "Set -DMARIONETTE_COURSE_DATA=DIR.")
endif()

# The layers, each using only those before it (docs/architecture.md): core has no GL;
# render draws with GL 3.3; app is the window. MARIONETTE_GUI=OFF builds core and CLI only.
add_subdirectory(src/core)
if(MARIONETTE_GUI)
  add_subdirectory(src/render)
  add_subdirectory(src/video)
  add_subdirectory(src/app)
endif()
add_subdirectory(src/cli)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
if(NOT MARIONETTE_SANITIZE)
  add_subdirectory(bench)
endif()
if(MARIONETTE_FUZZ)
  add_subdirectory(fuzz)
endif()
