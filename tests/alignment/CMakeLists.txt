pf_add_gtest(test_alignment
  SOURCES test_similarity_transform.cpp test_similarity_alignment.cpp
  LIBS pf_core
  LABELS alignment)
