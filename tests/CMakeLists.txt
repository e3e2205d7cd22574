find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per library; one test file per module.
function(hdcg_test name)
  cmake_parse_arguments(T "" "COST" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} hdcg_flags GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HDCG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    HDCG_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  # gtest and the standard headers every test file includes, parsed once per test binary, not once
  # per file: the test files are half of each build's compile time (issue 27: a CI under 15 min).
  # Test files are built one by one (their fixtures live in anonymous namespaces; the PCH covers
  # their cost), whatever CMAKE_UNITY_BUILD says for the libraries.
  set_target_properties(${name} PROPERTIES UNITY_BUILD OFF)
  target_precompile_headers(${name} PRIVATE <gtest/gtest.h> <algorithm> <filesystem> <functional> <map> <memory>
                            <set> <sstream> <string> <vector>)
  # GCC 12 reports std::string's operator+ inlined through the PCH as a memcpy past PTRDIFF_MAX or out of bounds (GCC
  # bug 105651, the false positive -Wno-restrict silences elsewhere): off for the tests only.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${name} PRIVATE -Wno-stringop-overflow -Wno-array-bounds)
  endif()
  # The tests' own code at -O1 whatever the build type, -O0 under GCC's sanitizers (the libraries they
  # test keep theirs): it runs little, and compiles a third faster. Not in the clang tree (asan preset):
  # there the oracles' enumeration in the test code ran twice as slow at -O0, more than the faster compile saved.
  if(HDCG_SANITIZE OR HDCG_TSAN)
    target_compile_options(${name} PRIVATE -O0)
  else()
    target_compile_options(${name} PRIVATE -O1)
  endif()
  if(HDCG_SANITIZE OR HDCG_TSAN OR HDCG_FUZZ)
    # test_util.h's kSanitized: the exhaustive oracles run one random model there, not several.
    target_compile_definitions(${name} PRIVATE HDCG_SANITIZED=1)
  endif()
  if(T_COST)
    # ctest starts costly tests first: the long accuracy tests do not run alone at the end.
    gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60 PROPERTIES COST ${T_COST})
  else()
    gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

hdcg_test(core_tests
  SOURCES core/world_test.cpp core/language_test.cpp core/schema_test.cpp core/symbols_test.cpp core/example_test.cpp
          core/features_test.cpp core/features/children_test.cpp core/features/words_test.cpp
          core/features/classes_test.cpp core/features/geometry_test.cpp core/features/counts_test.cpp core/features/ranks_test.cpp
          core/features/sets_test.cpp core/engine_test.cpp core/train_test.cpp core/train_options_test.cpp core/evaluation_test.cpp core/parser_test.cpp core/raw_text_test.cpp core/uncertainty_test.cpp core/wordnet_test.cpp
          core/factor_graph_test.cpp
  LIBS hdcg_core)

hdcg_test(corpus_tests
  SOURCES corpus/json_test.cpp corpus/formats_test.cpp corpus/h2sl_xml_test.cpp corpus/rules_compare_test.cpp
          corpus/model_io_test.cpp corpus/generator_test.cpp corpus/graph_dot_test.cpp corpus/agreement_test.cpp corpus/queue_test.cpp corpus/kinds_test.cpp
  LIBS hdcg_corpus LibXml2::LibXml2)

hdcg_test(annotator_tests
  SOURCES annotator/example_document_test.cpp annotator/session_test.cpp annotator/job_test.cpp annotator/training_test.cpp
          annotator/annotation_test.cpp annotator/suggestions_test.cpp annotator/autosave_test.cpp annotator/annotation_queue_test.cpp
  LIBS hdcg_annotator)

if(HDCG_GUI)
  hdcg_test(viz_tests
    SOURCES viz/map_canvas_test.cpp viz/world_inspector_test.cpp viz/corpus_panel_test.cpp viz/queue_panel_test.cpp viz/tree_view_test.cpp
            viz/file_dialog_test.cpp viz/training_panel_test.cpp viz/inference_panel_test.cpp viz/guide_panel_test.cpp
    LIBS hdcg_viz)
  hdcg_test(workbench_tests
    SOURCES app/workbench_shell_test.cpp app/annotate_workflow_test.cpp
    LIBS hdcg_workbench_shell)
endif()

# The whole-corpus accuracy tests: in the release pass only (the sanitizer pass skips building them:
# they train on whole corpora for minutes under ASan and exercise no code the other tests do not).
option(HDCG_INTEGRATION_TESTS "Build the whole-corpus accuracy tests" ON)
if(HDCG_INTEGRATION_TESTS)
  hdcg_test(integration_tests
    SOURCES integration/h2sl_accuracy_test.cpp integration/generalisation_test.cpp
    LIBS hdcg_corpus
    COST 1000)
endif()

hdcg_test(app_tests
  SOURCES app/cli_test.cpp
  LIBS hdcg_corpus)
target_compile_definitions(app_tests PRIVATE HDCG_CLI="$<TARGET_FILE:hdcg>")
add_dependencies(app_tests hdcg)

if(HDCG_GUI)
  hdcg_test(screenshot_tests
    SOURCES app/screenshot_test.cpp
    LIBS hdcg_core)
  target_link_libraries(screenshot_tests PRIVATE PkgConfig::IMGUI)
  target_compile_definitions(screenshot_tests PRIVATE HDCG_WORKBENCH="$<TARGET_FILE:hdcg-workbench>")
  add_dependencies(screenshot_tests hdcg-workbench)
  # The real window under Xvfb, driven with xdotool: open an example, add a
  # region, undo/redo, screenshot, quit.
  find_program(XVFB_RUN xvfb-run)
  find_program(XDOTOOL xdotool)
  if(XVFB_RUN AND XDOTOOL)
    add_test(NAME workbench_window_xvfb
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" ${CMAKE_CURRENT_SOURCE_DIR}/app/workbench_test.sh
                     $<TARGET_FILE:hdcg-workbench> ${CMAKE_SOURCE_DIR}/assets/corpus/navigation
                     ${CMAKE_BINARY_DIR}/workbench_window.png)
    # Alone (its xdotool steps are paced by sleeps, and a loaded machine could merge a press and release).
    set_tests_properties(workbench_window_xvfb PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
    # Idle CPU: the window waits for events (< 0.5 s of CPU in 10 idle seconds).
    add_test(NAME workbench_idle_cpu_xvfb
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24" ${CMAKE_CURRENT_SOURCE_DIR}/app/workbench_idle_test.sh
                     $<TARGET_FILE:hdcg-workbench> ${CMAKE_SOURCE_DIR}/assets/corpus/navigation 10 0.5)
    # Beside the other tests (it measures the window process's own CPU time, which they do not add to).
    set_tests_properties(workbench_idle_cpu_xvfb PROPERTIES TIMEOUT 120)
  endif()
endif()

# Installing and packaging (issue 30): an install into a fresh prefix run from the root folder, and the .deb.
# The release pass only: the sanitizer builds are for the tests, not for installing.
if(HDCG_GUI AND NOT HDCG_SANITIZE AND NOT HDCG_TSAN)
  add_test(NAME install_into_prefix COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  add_test(NAME package_deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/package_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
  # Both run the build folder's install script (install_manifest.txt): one at a time.
  set_tests_properties(install_into_prefix package_deb PROPERTIES TIMEOUT 300 RESOURCE_LOCK hdcg_install)
endif()

# The fuzz targets' regression test (and, with HDCG_FUZZ, the libFuzzer targets).
add_subdirectory(fuzz)
