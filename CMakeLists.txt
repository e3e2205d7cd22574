cmake_minimum_required(VERSION 3.25)
project(hdcg_workbench VERSION 0.1.0 LANGUAGES CXX)

option(HDCG_GUI "Build the workbench GUI (Dear ImGui + GLFW + OSMesa)" ON)
option(HDCG_TESTS "Build the test suite" ON)
option(HDCG_WERROR "Treat warnings as errors" OFF)
option(HDCG_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(HDCG_TSAN "Build with ThreadSanitizer" OFF)
option(HDCG_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; docs/fuzzing.md)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Warnings and sanitizers go on our targets only, through this interface target.
add_library(hdcg_flags INTERFACE)
target_compile_options(hdcg_flags INTERFACE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
# -Wshadow=local is GCC's; clang's nearest is -Wshadow-uncaptured-local (the fuzz preset builds with clang).
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  target_compile_options(hdcg_flags INTERFACE -Wshadow-uncaptured-local)
else()
  target_compile_options(hdcg_flags INTERFACE -Wshadow=local)
endif()
# GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(hdcg_flags INTERFACE -Wno-restrict)
endif()
if(HDCG_WERROR)
  target_compile_options(hdcg_flags INTERFACE -Werror)
endif()
if(HDCG_SANITIZE)
  # GCC 12 reports false -Wmaybe-uninitialized positives in libstdc++ under ASan.
  target_compile_options(hdcg_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                         -Wno-maybe-uninitialized)
  target_link_options(hdcg_flags INTERFACE -fsanitize=address,undefined)
endif()

# Fuzzing: every library is instrumented for coverage, ASan and UBSan; the
# fuzz targets alone link libFuzzer's main (tests/fuzz/CMakeLists.txt). The test
# suite links the same libraries (the asan preset: one tree for both); the
# coverage callbacks of those that do not link libFuzzer are the ASan runtime's.
if(HDCG_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HDCG_FUZZ needs clang (libFuzzer): use the 'fuzz' preset")
  endif()
  target_compile_options(hdcg_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined
                         # clang only: core/engine.h keeps a reference member it does not use (Grounder::schema_).
                         -Wno-unused-private-field)
  target_link_options(hdcg_flags INTERFACE -fsanitize=address,undefined)
endif()

if(HDCG_TSAN)
  target_compile_options(hdcg_flags INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(hdcg_flags INTERFACE -fsanitize=thread)
endif()

find_package(LibXml2 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

# The version and the git revision (core/version.h): the revision is read at every build, and only this small
# library is recompiled when it changes.
set(HDCG_VERSION_CPP ${CMAKE_BINARY_DIR}/generated/version_revision.cpp)
add_custom_target(hdcg_revision ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${HDCG_VERSION_CPP} -DVERSION=${PROJECT_VERSION}
          -P ${CMAKE_SOURCE_DIR}/cmake/revision.cmake
  BYPRODUCTS ${HDCG_VERSION_CPP}
  COMMENT "Reading the git revision")
add_library(hdcg_version STATIC core/version.cpp ${HDCG_VERSION_CPP})
set_source_files_properties(${HDCG_VERSION_CPP} PROPERTIES GENERATED ON SKIP_UNITY_BUILD_INCLUSION ON)
add_dependencies(hdcg_version hdcg_revision)
target_include_directories(hdcg_version PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(hdcg_version PRIVATE hdcg_flags)

# core/: the model. No file parsing, no UI.
add_library(hdcg_core
  core/world.cpp core/language.cpp core/schema.cpp core/symbols.cpp core/example.cpp
  core/features.cpp core/features/children.cpp core/features/words.cpp core/features/classes.cpp
  core/features/geometry.cpp core/features/counts.cpp core/features/ranks.cpp core/features/sets.cpp core/engine.cpp core/train.cpp core/train_options.cpp core/evaluation.cpp core/parser.cpp core/raw_text.cpp core/uncertainty.cpp core/experiment.cpp
  core/factor_graph.cpp core/wordnet.cpp)
add_library(hdcg::core ALIAS hdcg_core)
# The inference hot path (engine, features) is compiled on its own even in a unity build: in one large
# translation unit GCC's unit-growth limit stops inlining the feature evaluation (25 % slower, hdcg bench).
# (Not under the sanitizers, where speed is not measured and a unity build saves compile time.)
if(NOT HDCG_SANITIZE AND NOT HDCG_TSAN AND NOT HDCG_FUZZ)
  set_source_files_properties(core/engine.cpp core/features.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
target_include_directories(hdcg_core PUBLIC ${CMAKE_SOURCE_DIR})
# Snowball's stemmer (libstemmer-dev: no CMake or pkg-config file) for the parser's backoff.
find_path(STEMMER_INCLUDE_DIR libstemmer.h REQUIRED)
find_library(STEMMER_LIBRARY stemmer REQUIRED)
# WordNet 3.0 (wordnet-dev: libwordnet, no CMake or pkg-config file) for Domain::wordnet;
# its database is wordnet-base's /usr/share/wordnet, read at run time.
find_path(WORDNET_INCLUDE_DIR wn.h REQUIRED)
find_library(WORDNET_LIBRARY wordnet REQUIRED)
target_include_directories(hdcg_core SYSTEM PRIVATE ${STEMMER_INCLUDE_DIR} ${WORDNET_INCLUDE_DIR})
target_link_libraries(hdcg_core PUBLIC hdcg_version PRIVATE hdcg_flags Eigen3::Eigen ${STEMMER_LIBRARY} ${WORDNET_LIBRARY})

# corpus/: every reader and writer, behind one registry.
add_library(hdcg_corpus
  corpus/json.cpp corpus/native_json.cpp corpus/h2sl_xml.cpp corpus/formats.cpp corpus/rules_compare.cpp corpus/model_io.cpp corpus/generator.cpp
  corpus/graph_dot.cpp
  corpus/agreement.cpp corpus/queue.cpp corpus/kinds.cpp)
add_library(hdcg::corpus ALIAS hdcg_corpus)
# nlohmann-json reads JSON (corpus/json.cpp only: the header stays out of everything else).
target_link_libraries(hdcg_corpus PUBLIC hdcg_core PRIVATE hdcg_flags LibXml2::LibXml2 nlohmann_json::nlohmann_json)

# annotator/: documents, editing commands, undo, the session and its background jobs. No UI.
find_package(Threads REQUIRED)
add_library(hdcg_annotator annotator/example_document.cpp annotator/session.cpp annotator/session_annotate.cpp annotator/training.cpp annotator/annotation_queue.cpp
            annotator/annotation.cpp annotator/suggestions.cpp annotator/autosave.cpp annotator/inspection.cpp)
target_link_libraries(hdcg_annotator PUBLIC hdcg_corpus Threads::Threads PRIVATE hdcg_flags)

# viz/ plots as SVG: no GL, no ImGui (the GUI parts of viz/ come with the workbench).
add_library(hdcg_viz_plot viz/svg_plot.cpp)
target_include_directories(hdcg_viz_plot PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(hdcg_viz_plot PRIVATE hdcg_flags)

# The headless CLI: links no GL and no ImGui. No binary has a source path baked in: the bundled assets
# are found at run time (corpus/formats.h, assets_dir()).
find_package(CLI11 CONFIG REQUIRED)
add_executable(hdcg app/cli_main.cpp app/cli_commands.cpp app/cli_engine.cpp app/cli_bench.cpp app/cli_experiment.cpp
  app/cli_annotate.cpp app/cli_queue.cpp)
target_link_libraries(hdcg PRIVATE hdcg_annotator hdcg_corpus hdcg_viz_plot hdcg_flags CLI11::CLI11)

if(HDCG_GUI)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  find_package(glfw3 REQUIRED)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
  # viz/: the ImGui drawing (map canvas, trees, panels); testable without a display.
  add_library(hdcg_viz viz/panels.cpp viz/layout.cpp viz/map_canvas.cpp viz/world_inspector.cpp viz/corpus_panel.cpp viz/queue_panel.cpp viz/tree_panel.cpp
              viz/tree_view.cpp viz/file_dialog.cpp viz/line_plot.cpp viz/training_panel.cpp viz/evaluation_panel.cpp
              viz/annotation_panel.cpp viz/inference_panel.cpp viz/guide_panel.cpp)
  target_link_libraries(hdcg_viz PUBLIC hdcg_annotator PkgConfig::IMGUI Threads::Threads PRIVATE hdcg_flags)
  # Offscreen rendering: Mesa's EGL surfaceless platform (no display needed).
  add_library(hdcg_viz_offscreen viz/offscreen.cpp)
  target_include_directories(hdcg_viz_offscreen PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(hdcg_viz_offscreen PUBLIC OpenGL::EGL OpenGL::GL PRIVATE hdcg_flags PkgConfig::IMGUI)

  add_library(hdcg_workbench_shell app/workbench.cpp app/settings.cpp)
  target_link_libraries(hdcg_workbench_shell PUBLIC hdcg_viz PRIVATE hdcg_flags)

  add_executable(hdcg-workbench app/workbench_main.cpp)
  target_link_libraries(hdcg-workbench PRIVATE hdcg_workbench_shell hdcg_viz hdcg_viz_offscreen hdcg_flags PkgConfig::IMGUI glfw OpenGL::GL ${CMAKE_DL_LIBS})
endif()

include(GNUInstallDirs)
include(cmake/install.cmake)

if(HDCG_TESTS)
  enable_testing()
  add_subdirectory(tests)  # with tests/fuzz
elseif(HDCG_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
