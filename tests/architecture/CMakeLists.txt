# The declared order of the layers and of core's areas, checked against the sources' #includes.
pf_add_gtest(test_architecture SOURCES test_include_order.cpp LABELS architecture)
target_compile_definitions(test_architecture PRIVATE
  PLASTICFIT_CORE_AREAS="${PROJECT_BINARY_DIR}/core_areas.txt")
