# Writing volumes (label maps) as NIfTI and reading them back with the project's reader.
pf_add_gtest(test_volume_writer
  SOURCES test_volume_writer.cpp
  LIBS pf_io_volume pf_test_support
  LABELS io_volume)
