find_package(ZLIB REQUIRED)
pf_add_gtest(test_io_volume
  SOURCES
    test_nifti_volumes.cpp
    test_nifti_transforms.cpp
    test_dicom_series.cpp
    test_dicom_files.cpp
    test_slice_stack.cpp
    test_bad_inputs.cpp
  LIBS pf_io_volume pf_test_support ZLIB::ZLIB
  LABELS io_volume)
