find_package(GTest REQUIRED)
include(GoogleTest)

# pf_add_gtest(NAME SOURCES a.cpp b.cpp LIBS pf_core ...): one GoogleTest executable whose test
# cases ctest runs one by one. Tests read the real data of tests/data through
# PLASTICFIT_TEST_DATA and write artefacts under PLASTICFIT_TEST_OUTPUT.
set(PLASTICFIT_TEST_OUTPUT "${PROJECT_BINARY_DIR}/test-output")
file(MAKE_DIRECTORY "${PLASTICFIT_TEST_OUTPUT}")
function(pf_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main ${ARG_LIBS} pf_warnings)
  target_compile_definitions(${name} PRIVATE
    PLASTICFIT_TEST_DATA="${PLASTICFIT_TEST_DATA}"
    PLASTICFIT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PLASTICFIT_TEST_OUTPUT="${PLASTICFIT_TEST_OUTPUT}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(support)

# Every test folder with a CMakeLists.txt is picked up, so adding a suite touches no shared list.
file(GLOB test_dirs LIST_DIRECTORIES true RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt")
list(SORT test_dirs)
foreach(file ${test_dirs})
  get_filename_component(dir "${file}" DIRECTORY)
  # The app's suites (gui, gui_*) need the GUI build.
  if(NOT dir STREQUAL "support" AND (PLASTICFIT_BUILD_GUI OR NOT dir MATCHES "^gui(_|$)"))
    add_subdirectory(${dir})
  endif()
endforeach()
