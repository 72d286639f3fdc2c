pvtc_add_library(codec
  SOURCES volume.cpp format.cpp profile.cpp group_codec.cpp
  PUBLIC_DEPS pvtc::util
  PRIVATE_DEPS TBB::tbb)
pvtc_add_tests(codec_tests
  SOURCES format_test.cpp volume_test.cpp
  LIBS pvtc::codec)
