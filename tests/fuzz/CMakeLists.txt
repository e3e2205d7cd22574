# Fuzz targets (docs/fuzzing.md). The targets' functions are a library shared
# by the libFuzzer mains (HDCG_FUZZ=ON, clang) and the regression test that
# runs tests/data/fuzz/<target>/* through them (HDCG_TESTS=ON, any compiler).
set(HDCG_FUZZ_TARGETS
  fuzz_h2sl_xml fuzz_h2sl_world fuzz_h2sl_rules fuzz_h2sl_grammar
  fuzz_json fuzz_json_example fuzz_json_world fuzz_json_schema fuzz_json_model fuzz_json_grammar
  fuzz_ptb fuzz_parse fuzz_roundtrip_json fuzz_roundtrip_h2sl
  fuzz_journal fuzz_engine_ptb fuzz_parse_nbest fuzz_queue fuzz_kinds)

set(_fuzz_sources fuzz_common.cpp)
foreach(t IN LISTS HDCG_FUZZ_TARGETS)
  list(APPEND _fuzz_sources ${t}.cpp)
endforeach()
add_library(hdcg_fuzz_targets STATIC ${_fuzz_sources})
set_target_properties(hdcg_fuzz_targets PROPERTIES UNITY_BUILD OFF)  # each target's helpers are its own
target_link_libraries(hdcg_fuzz_targets PUBLIC hdcg_annotator hdcg_corpus PRIVATE hdcg_flags)
target_compile_definitions(hdcg_fuzz_targets PRIVATE HDCG_FUZZ_BASE_DIR="${CMAKE_SOURCE_DIR}/assets/corpus/navigation")

if(HDCG_TESTS)
  hdcg_test(fuzz_regression_tests
    SOURCES fuzz_regressions_test.cpp
    LIBS hdcg_fuzz_targets)
endif()

if(HDCG_FUZZ)
  # One binary for every target, linked once (18 ASan+coverage links cost CI half a minute), and one
  # symbolic link per target: the name it is run by picks the target (fuzz_main.cpp).
  add_executable(hdcg_fuzz fuzz_main.cpp)
  target_link_libraries(hdcg_fuzz PRIVATE hdcg_fuzz_targets hdcg_flags)
  target_link_options(hdcg_fuzz PRIVATE -fsanitize=fuzzer)
  foreach(t IN LISTS HDCG_FUZZ_TARGETS)
    add_custom_command(TARGET hdcg_fuzz POST_BUILD
      COMMAND ${CMAKE_COMMAND} -E create_symlink hdcg_fuzz $<TARGET_FILE_DIR:hdcg_fuzz>/${t} VERBATIM)
  endforeach()
  add_executable(hdcg_fuzz_seeds fuzz_seeds.cpp)
  target_link_libraries(hdcg_fuzz_seeds PRIVATE hdcg_corpus hdcg_flags)
  add_custom_target(fuzz_all DEPENDS hdcg_fuzz hdcg_fuzz_seeds)
endif()
