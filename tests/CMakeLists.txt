find_package(GTest REQUIRED)
include(GoogleTest)

# One folder of tests per area of the tree; each has its own CMakeLists.txt.
foreach(area core skinning weights render app fuzz)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
