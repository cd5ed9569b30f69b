# FindTetGen: Debian's libtet1.5-dev ships no CMake config.
# Defines TetGen::TetGen. TETLIBRARY must be defined for every user of tetgen.h: without it the
# library entry point tetrahedralize(char*, ...) is not declared and TetGen calls exit() on errors
# instead of throwing.
find_path(TETGEN_INCLUDE_DIR tetgen.h)
find_library(TETGEN_LIBRARY tet)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(TetGen REQUIRED_VARS TETGEN_LIBRARY TETGEN_INCLUDE_DIR)

if(TetGen_FOUND AND NOT TARGET TetGen::TetGen)
  add_library(TetGen::TetGen UNKNOWN IMPORTED)
  set_target_properties(TetGen::TetGen PROPERTIES
    IMPORTED_LOCATION "${TETGEN_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${TETGEN_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS "TETLIBRARY")
endif()
mark_as_advanced(TETGEN_INCLUDE_DIR TETGEN_LIBRARY)
