# container/: the container file (container.h), its stage-1 LZO codec, DDS export and KTX export (ASTC).
pvtc_add_library(container
  SOURCES layout.cpp header_bytes.cpp stage1.cpp writer.cpp reader.cpp write.cpp verify.cpp dds.cpp ktx.cpp decode.cpp
          json_report.cpp quality.cpp part.cpp
  PUBLIC_DEPS pvtc::codec pvtc::util
  PRIVATE_DEPS PkgConfig::LZO2 PkgConfig::XXHASH TBB::tbb nlohmann_json::nlohmann_json)
pvtc_add_tests(container_tests
  SOURCES container_test.cpp bad_input_test.cpp byte_flip_test.cpp direct_read_test.cpp dds_test.cpp ktx_test.cpp astc_container_test.cpp part_test.cpp
  LIBS pvtc::container TBB::tbb OpenImageIO::OpenImageIO)
