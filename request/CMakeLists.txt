# request/: what the front ends ask for, in their shared words: the requests of pvtc encode and pvtc render
# with their defaults, and how their words become the libraries' options. cli/ and python/ both call it, so
# a default, a word list or a check is written once (docs/architecture.md). GL-free: it names a driver only
# through gpu/'s driver names (mesa_driver.cpp, probe.cpp's default model), never a context.
pvtc_add_library(request
  SOURCES encode_request.cpp range_origin.cpp raw_request.cpp render_request.cpp
  PUBLIC_DEPS pvtc::io pvtc::container pvtc::reference pvtc::codec pvtc::util
  PRIVATE_DEPS pvtc::gpu)
pvtc_add_tests(request_tests SOURCES request_test.cpp LIBS pvtc::request)
