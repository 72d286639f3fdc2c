# player/: the out-of-core player (SPEC §5, §6, §10): loader threads read and LZO-decompress groups into a
# bounded ring of staging buffers, the GL thread uploads them through PBOs and renders a turning view.
pvtc_add_library(player
  SOURCES byte_gauge.cpp buffer_pool.cpp staging_ring.cpp page_cache.cpp play_schedule.cpp play_controls.cpp player.cpp play_stats.cpp
  PUBLIC_DEPS pvtc::gpu pvtc::container pvtc::reference pvtc::codec pvtc::util Threads::Threads
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

pvtc_add_tests(player_tests
  SOURCES buffer_pool_test.cpp staging_ring_test.cpp play_schedule_test.cpp page_cache_test.cpp play_controls_test.cpp
          play_stats_test.cpp
  LIBS pvtc::player nlohmann_json::nlohmann_json)

# Tests that play files through a GL context (llvmpipe on CI): they fail, never skip, without EGL / GL.
pvtc_add_tests(player_gl_tests
  SOURCES player_test.cpp
  LIBS pvtc::player PkgConfig::XXHASH
  LABELS gl)

# Damaged and truncated files, also while playing (issue #8), and the interactive path's jumps.
pvtc_add_tests(player_fault_tests
  SOURCES player_fault_test.cpp
  LIBS pvtc::player PkgConfig::XXHASH
  LABELS gl fault)
