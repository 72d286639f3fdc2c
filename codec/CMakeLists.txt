pvtc_add_library(codec
  SOURCES volume.cpp format.cpp profile.cpp palette.cpp block_decode.cpp block_encode.cpp block_error.cpp
          block_cluster_fit.cpp block_descent.cpp group_codec.cpp metrics.cpp vtc_layout.cpp packed_palette.cpp
          fast_decode.cpp fast_decode_avx2.cpp astc_ise.cpp astc_partition.cpp astc_endpoints.cpp
          astc_block.cpp astc_model.cpp astc_decode.cpp astc_group_decode.cpp astc_encode.cpp astc_footprints.cpp
  PUBLIC_DEPS pvtc::util
  PRIVATE_DEPS TBB::tbb astcenc::astcenc)
# The block encoder's inner loops (palette errors, partition scans) are written to vectorise; -O3 lets GCC
# do it (fp contraction stays off globally, so results do not depend on this).
set_source_files_properties(block_encode.cpp block_error.cpp block_cluster_fit.cpp block_descent.cpp
                            PROPERTIES COMPILE_OPTIONS -O3)
pvtc_add_tests(codec_tests
  SOURCES format_test.cpp profile_test.cpp volume_test.cpp palette_test.cpp block_decode_test.cpp ccc_test.cpp
          block_encode_test.cpp group_codec_test.cpp metrics_test.cpp vtc_layout_test.cpp fast_decode_test.cpp
          block_range_test.cpp
  LIBS pvtc::codec)
# The ASTC tests' oracle is ARM's libastcenc (the ASTC encoder, astc_encode.cpp, links it too; the decoder,
# astc_decode.cpp, never calls it).
pvtc_add_tests(codec_astc_tests
  SOURCES astc_decode_test.cpp astc_encode_test.cpp
  LIBS pvtc::codec astcenc::astcenc)
