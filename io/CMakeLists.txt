# io/: importers (raw, NRRD, NIfTI-1, numbered sequences, the container) and NRRD output; see load.h.

pvtc_add_library(io
  SOURCES load.cpp detect.cpp sequence.cpp raw_reader.cpp nrrd_reader.cpp nrrd_writer.cpp nifti_reader.cpp
          container_input.cpp teem_support.cpp voxel_convert.cpp options.cpp
  PUBLIC_DEPS pvtc::codec pvtc::util
  PRIVATE_DEPS pvtc::container pvtc_teem pvtc_nifti2 ZLIB::ZLIB BZip2::BZip2)
pvtc_add_tests(io_tests
  SOURCES raw_reader_test.cpp nrrd_test.cpp nifti_test.cpp sequence_test.cpp load_test.cpp options_test.cpp container_input_test.cpp
  LIBS pvtc::io pvtc::container ZLIB::ZLIB BZip2::BZip2)
