cmake_minimum_required(VERSION 3.25)
project(PlasticFit VERSION 0.1.0
  DESCRIPTION "Personalised anatomy from MRI/CT scans with plastic strains and FEM"
  HOMEPAGE_URL "https://plasticfit.example.org"
  LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # Paths relative to the source tree, so a fresh clone elsewhere (CI) hits the same cache.
  set(PLASTICFIT_CCACHE ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
    CCACHE_NOHASHDIR=true CCACHE_SLOPPINESS=pch_defines,time_macros ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PLASTICFIT_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${PLASTICFIT_CCACHE})
endif()

option(PLASTICFIT_BUILD_GUI "Build the Qt application and the VTK viewers" ON)
option(PLASTICFIT_BUILD_TESTS "Build the tests" ON)
# Hardening builds (preset `sanitize`): everything with ASan+UBSan, and with PLASTICFIT_FUZZ the
# libFuzzer targets of fuzz/ (clang only) with coverage instrumentation of our parsers (io/).
option(PLASTICFIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PLASTICFIT_FUZZ "Build the libFuzzer targets in fuzz/ (clang; implies PLASTICFIT_SANITIZE)" OFF)
if(PLASTICFIT_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PLASTICFIT_FUZZ needs clang (libFuzzer): configure with the `sanitize` preset")
endif()
if(PLASTICFIT_SANITIZE OR PLASTICFIT_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The real scans and files the tests, fuzz seeds and benchmarks read (tests/data/NOTICE.md).
set(PLASTICFIT_TEST_DATA "${PROJECT_SOURCE_DIR}/tests/data")

include(GNUInstallDirs)

# --- dependencies (Debian 12 packages; see packaging/debian-packages.txt) ---
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CHOLMOD REQUIRED)
find_package(TetGen REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(ITK 5.2 REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIONIFTI ITKIOGDCM ITKIONRRD)
set(PLASTICFIT_VTK_IO_COMPONENTS CommonCore CommonDataModel IOGeometry IOPLY IOLegacy IOXML
  FiltersCore FiltersGeneral FiltersGeometry FiltersModeling ImagingCore ImagingGeneral ImagingMorphological)
if(PLASTICFIT_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Gui Concurrent Test)
  find_package(VTK 9.1 REQUIRED COMPONENTS ${PLASTICFIT_VTK_IO_COMPONENTS}
    GUISupportQt RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation
    InteractionStyle InteractionWidgets ImagingColor ImagingGeneral)
else()
  find_package(VTK 9.1 REQUIRED COMPONENTS ${PLASTICFIT_VTK_IO_COMPONENTS})
endif()

# Warnings for our own code only.
add_library(pf_warnings INTERFACE)
target_compile_options(pf_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-deprecated-copy)

add_subdirectory(core)
add_subdirectory(io)
if(PLASTICFIT_BUILD_GUI)
  add_subdirectory(viewers)
endif()
add_subdirectory(app)
if(PLASTICFIT_BUILD_GUI)
  # `cmake --build --preset release --target demo`: open the app on the bundled demo case.
  add_custom_target(demo COMMAND plasticfit --demo USES_TERMINAL
    COMMENT "Opening PlasticFit on the demo case")
endif()
add_subdirectory(resources)
add_subdirectory(workflow)
add_subdirectory(packaging)

if(PLASTICFIT_BUILD_TESTS OR PLASTICFIT_FUZZ)
  enable_testing()
endif()
if(PLASTICFIT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(PLASTICFIT_FUZZ)
  add_subdirectory(fuzz)
endif()
