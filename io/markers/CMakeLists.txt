add_library(pf_io_markers STATIC
  csv_text.cpp
  fcsv.cpp
  marker_csv.cpp
  markups_json.cpp
)
target_include_directories(pf_io_markers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pf_io_markers PUBLIC pf_core pf_io_common
  PRIVATE nlohmann_json::nlohmann_json pf_warnings)
