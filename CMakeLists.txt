cmake_minimum_required(VERSION 3.25)
project(forage VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Determinism contract (docs/determinism.md): build flags must not change result bits. Fast-math
# and x87 arithmetic are refused here; fused multiply-add is switched off on every target after
# the user's flags (so -march=native keeps its other instructions but cannot fuse), and
# src/engine/math/fp_guard.h makes any configuration that slips past this fail to compile.
foreach(flag IN ITEMS -ffast-math -Ofast -funsafe-math-optimizations -fassociative-math
                      -freciprocal-math -ffinite-math-only -mfpmath=387 -mfpmath=both)
  string(FIND "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE} ${CMAKE_CXX_FLAGS_RELWITHDEBINFO}"
              "${flag}" found)
  if(NOT found EQUAL -1)
    message(FATAL_ERROR "${flag} changes floating-point results between builds, which breaks "
                        "forage's determinism contract (docs/determinism.md); remove it")
  endif()
endforeach()
set(FORAGE_FP_FLAGS -ffp-contract=off -fno-fast-math)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  list(APPEND FORAGE_FP_FLAGS -mno-fma -mno-fma4)
endif()
add_compile_options(${FORAGE_FP_FLAGS} -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                    -Wno-sign-conversion)
# Eigen's explicit SIMD (packet) code sums in an order that depends on the vector width the
# flags allow (SSE2 vs AVX); scalar Eigen sums the same way under any -march.
add_compile_definitions(EIGEN_DONT_VECTORIZE)

option(FORAGE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FORAGE_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
# ODE must be the shared library: forage's dRandInt overrides libode's only through dynamic
# symbol binding (docs/determinism.md); a start-up self-check refuses to simulate otherwise.
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(Threads REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
# SLEEF's scalar pure-C functions: the CPU-independent libm (src/engine/math/det_math.h).
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)

# Defaults compiled into the binary so that `forage` works from any directory; the files in
# the source tree stay the ones to read and edit.
function(forage_embed input function output)
  if(IS_ABSOLUTE ${input})
    set(path ${input})
  else()
    set(path ${CMAKE_SOURCE_DIR}/${input})
  endif()
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${path} -DOUTPUT=${output}
            -DFUNCTION=${function} -DSOURCE_NAME=${input} -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${path} ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
    COMMENT "Embedding ${input}")
endfunction()
set(GENERATED ${CMAKE_BINARY_DIR}/generated)
forage_embed(descriptions/sims-walker.desc default_description_text ${GENERATED}/default_description.cpp)
forage_embed(experiments/demo/default.toml default_config_text ${GENERATED}/default_config.cpp)
forage_embed(experiments/world/default.toml DefaultWorldTextEmbedded ${GENERATED}/default_world.cpp)

add_library(forage_engine STATIC
  src/engine/util/status.cpp
  src/engine/util/number_format.cpp
  src/engine/util/text_checks.cpp
  src/engine/util/hex.cpp
  src/engine/util/toml_text.cpp
  src/engine/util/config_schema.cpp
  src/engine/util/stop_request.cpp
  src/engine/rng/philox_stream.cpp
  src/engine/rng/distributions.cpp
  src/engine/math/det_math.cpp
  src/engine/math/libm_interposition.cpp
  src/engine/sim/build_fingerprint.cpp
  src/engine/genome/neuron_type.cpp
  src/engine/genome/genome_check.cpp
  src/engine/genome/genome_binary.cpp
  src/engine/genome/genome_text.cpp
  src/engine/genome/description.cpp
  src/engine/genome/description_schema.cpp
  src/engine/genome/description_lexer.cpp
  src/engine/genome/description_parser.cpp
  src/engine/genome/random_genome.cpp
  src/engine/genome/genome_draw.cpp
  src/engine/genome/genome_edit.cpp
  src/engine/genome/mutation.cpp
  src/engine/genome/recombination.cpp
  src/engine/genome/growth.cpp
  src/engine/genome/genome_summary.cpp
  src/engine/brain/neuron_eval.cpp
  src/engine/brain/wiring.cpp
  src/engine/brain/sims_controller.cpp
  src/engine/brain/ctrnn_controller.cpp
  src/engine/brain/controllers.cpp
  src/engine/fitness/fitness.cpp
  src/engine/sim/evaluation_spec.cpp
  src/engine/sim/physics_keys.cpp
  src/engine/sim/paper_sensors.cpp
  src/engine/sim/ode_runtime.cpp
  src/engine/sim/creature.cpp
  src/engine/sim/contacts.cpp
  src/engine/sim/evaluation.cpp
  src/engine/sim/evaluation_json.cpp
  src/engine/sim/local_evaluator.cpp
  src/engine/sim/evaluation_queue.cpp
  src/engine/sim/finished_jobs.cpp
  src/engine/sim/evaluation_codec.cpp
  src/engine/evolve/experiment_config.cpp
  src/engine/evolve/selection.cpp
  src/engine/evolve/organism_id.cpp
  src/engine/evolve/evolution.cpp
  src/engine/forage/foraging_map.cpp
  src/engine/forage/knockout.cpp
  src/engine/forage/steering_assay.cpp
  src/engine/world/world_config.cpp
  src/engine/world/world_state.cpp
  src/engine/world/world.cpp
  src/engine/world/step_workers.cpp
  src/engine/world/world_epoch_codec.cpp
  ${GENERATED}/default_description.cpp
  ${GENERATED}/default_config.cpp
  ${GENERATED}/default_world.cpp)
target_include_directories(forage_engine PUBLIC ${CMAKE_SOURCE_DIR}/src ${RANDOM123_INCLUDE_DIR})
target_link_libraries(forage_engine PUBLIC PkgConfig::XXHASH PkgConfig::ODE PkgConfig::SLEEF
                      Eigen3::Eigen Threads::Threads ${CMAKE_DL_LIBS})
# The fingerprint records the flags the engine was really compiled with (docs/determinism.md).
string(TOUPPER "${CMAKE_BUILD_TYPE}" FORAGE_BUILD_TYPE_UPPER)
string(JOIN " " FORAGE_FP_FLAGS_TEXT ${FORAGE_FP_FLAGS})
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${FORAGE_BUILD_TYPE_UPPER}} ${FORAGE_FP_FLAGS_TEXT}"
       FORAGE_COMPILE_FLAGS_TEXT)
string(REGEX REPLACE "  +" " " FORAGE_COMPILE_FLAGS_TEXT "${FORAGE_COMPILE_FLAGS_TEXT}")
set_source_files_properties(src/engine/sim/build_fingerprint.cpp PROPERTIES COMPILE_DEFINITIONS
  "FORAGE_COMPILE_FLAGS=\"${FORAGE_COMPILE_FLAGS_TEXT}\";FORAGE_COMPILER_ID=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\";FORAGE_ODE_VERSION=\"${ODE_VERSION}\";FORAGE_VERSION=\"${PROJECT_VERSION}\"")

pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
forage_embed(migrations/0001_initial.sql migration_0001_text ${GENERATED}/migration_0001.cpp)
forage_embed(migrations/0002_checkpoints_and_seals.sql migration_0002_text ${GENERATED}/migration_0002.cpp)
forage_embed(migrations/0003_key_organisms.sql migration_0003_text ${GENERATED}/migration_0003.cpp)
forage_embed(migrations/0004_maps_and_profiles.sql migration_0004_text ${GENERATED}/migration_0004.cpp)
forage_embed(migrations/0005_record_seals_and_map_contexts.sql migration_0005_text ${GENERATED}/migration_0005.cpp)
forage_embed(migrations/0006_implausible_outcome.sql migration_0006_text ${GENERATED}/migration_0006.cpp)
forage_embed(migrations/0007_knockouts.sql migration_0007_text ${GENERATED}/migration_0007.cpp)
forage_embed(migrations/0008_experiment_plugins.sql migration_0008_text ${GENERATED}/migration_0008.cpp)
forage_embed(migrations/0009_executions.sql migration_0009_text ${GENERATED}/migration_0009.cpp)
forage_embed(migrations/0010_compact_layout.sql migration_0010_text ${GENERATED}/migration_0010.cpp)
forage_embed(migrations/0011_open_world.sql migration_0011_text ${GENERATED}/migration_0011.cpp)
forage_embed(migrations/0012_rejected_draws_and_assays.sql migration_0012_text ${GENERATED}/migration_0012.cpp)
forage_embed(migrations/0013_unfinished_jobs.sql migration_0013_text ${GENERATED}/migration_0013.cpp)
forage_embed(migrations/0014_short_checkpoints.sql migration_0014_text ${GENERATED}/migration_0014.cpp)
add_library(forage_store STATIC
  src/store/browse_queries.cpp
  src/store/sqlite.cpp
  src/store/migrations.cpp
  src/store/table_catalogue.cpp
  src/store/lineage_store.cpp
  src/store/store_queries.cpp
  ${GENERATED}/migration_0001.cpp
  ${GENERATED}/migration_0002.cpp
  ${GENERATED}/migration_0003.cpp
  ${GENERATED}/migration_0004.cpp
  ${GENERATED}/migration_0005.cpp
  ${GENERATED}/migration_0006.cpp
  ${GENERATED}/migration_0007.cpp
  ${GENERATED}/migration_0008.cpp
  ${GENERATED}/migration_0009.cpp
  ${GENERATED}/migration_0010.cpp
  ${GENERATED}/migration_0011.cpp
  ${GENERATED}/migration_0012.cpp
  ${GENERATED}/migration_0013.cpp
  ${GENERATED}/migration_0014.cpp
  src/store/genome_rows.cpp
  src/store/layout_functions.cpp
  src/store/executions.cpp
  src/store/merge.cpp
  src/store/exports.cpp
  src/store/foraging_store.cpp
  src/store/unfinished_jobs.cpp
  src/store/key_store.cpp
  src/store/store_rows.cpp
  src/store/seals.cpp
  src/store/file_identity.cpp
  src/store/file_placement.cpp
  src/store/writer_lock.cpp
  src/store/store_file_descriptor.cpp
  src/store/bounded_printf.cpp
  src/store/integrity.cpp
  src/store/world_store.cpp)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
target_link_libraries(forage_store PUBLIC forage_engine PkgConfig::SQLITE3 PkgConfig::ZSTD)

# Orchestration between the engine and the commands: evolution runs and stages, key
# ranking, replay and verify. It reaches the store only through the store's functions.
add_library(forage_run STATIC
  src/run/evolution_driver.cpp
  src/run/key_ranking.cpp
  src/run/replay.cpp
  src/run/stored_evaluation.cpp
  src/run/divergence.cpp
  src/run/world_driver.cpp
  src/run/world_epoch_runner.cpp
  src/run/verify.cpp
  src/run/kept_work.cpp
  src/run/measurements.cpp
  src/run/world_stretch.cpp
  src/run/plugin_loader.cpp
  src/run/mpi_evaluator.cpp)
target_link_libraries(forage_run PUBLIC forage_store forage_engine ${CMAKE_DL_LIBS})
# MPI (OpenMPI from scripts/install-deps.sh) is optional: without it `mpirun forage` is refused
# and everything else works alike. Only src/run/mpi_evaluator.cpp includes mpi.h.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_link_libraries(forage_run PUBLIC MPI::MPI_CXX)
  target_compile_definitions(forage_run PRIVATE FORAGE_WITH_MPI)
endif()
# Figures (maps, profiles, histories) as PNG, SVG and PDF: Debian's cairo draws them, in
# DejaVu Sans (fonts-dejavu-core); the layer needs nothing of the store, run or cli.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf)
add_library(forage_figure STATIC
  src/figure/figure.cpp
  src/figure/axis_ticks.cpp
  src/figure/chart.cpp
  src/figure/plots.cpp)
target_link_libraries(forage_figure PUBLIC forage_engine PkgConfig::CAIRO)

# The viewer pages (forage watch, forage serve) inline Debian's three.js (libjs-three), so that a
# page needs no network; the files are read at build time, never fetched.
find_file(THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH REQUIRED)
find_file(THREE_ORBIT_JS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls
          NO_DEFAULT_PATH REQUIRED)
forage_embed(${THREE_JS} three_js_text ${GENERATED}/three_js.cpp)
forage_embed(${THREE_ORBIT_JS} three_orbit_controls_text ${GENERATED}/three_orbit_controls.cpp)
forage_embed(src/viewer/watch_page.html watch_page_text ${GENERATED}/watch_page.cpp)
forage_embed(src/viewer/world_page.html world_page_text ${GENERATED}/world_page.cpp)
forage_embed(src/viewer/viewer_common.js viewer_common_js_text ${GENERATED}/viewer_common_js.cpp)
forage_embed(src/viewer/viewer_common.css viewer_common_css_text ${GENERATED}/viewer_common_css.cpp)

add_library(forage_viewer STATIC
  ${GENERATED}/three_js.cpp
  ${GENERATED}/three_orbit_controls.cpp
  ${GENERATED}/watch_page.cpp
  ${GENERATED}/world_page.cpp
  ${GENERATED}/viewer_common_js.cpp
  ${GENERATED}/viewer_common_css.cpp
  src/viewer/watch_page.cpp
  src/viewer/evaluation_recording.cpp)
target_link_libraries(forage_viewer PUBLIC forage_engine)

# forage serve: the store as a local website (Debian's cpp-httplib, libcpp-httplib-dev).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(Threads REQUIRED)
add_library(forage_serve STATIC
  src/serve/store_reader.cpp
  src/serve/html.cpp
  src/serve/brain_graph.cpp
  src/serve/pages.cpp
  src/serve/census_figure.cpp
  src/serve/organism_watch.cpp
  src/serve/measure_request.cpp
  src/serve/server.cpp)
target_link_libraries(forage_serve PRIVATE PkgConfig::HTTPLIB)
target_link_libraries(forage_serve PUBLIC forage_run forage_viewer forage_store forage_figure forage_engine
                      Threads::Threads)

# include/forage/: the plugin API, the one header a plugin includes.
target_include_directories(forage_engine PUBLIC ${CMAKE_SOURCE_DIR}/include)
target_compile_definitions(forage_store PRIVATE FORAGE_VERSION="${PROJECT_VERSION}")

add_executable(forage
  src/cli/watch_command.cpp
  src/cli/world_commands.cpp
  src/cli/world_watch.cpp
  src/cli/export_command.cpp
  src/cli/tables_command.cpp
  src/cli/main.cpp
  src/cli/command_help.cpp
  src/cli/plugin_commands.cpp
  src/cli/config_commands.cpp
  src/cli/genome_commands.cpp
  src/cli/eval_command.cpp
  src/cli/eval_spec_options.cpp
  src/cli/store_commands.cpp
  src/cli/store_options.cpp
  src/cli/reading_commands.cpp
  src/cli/check_commands.cpp
  src/cli/table_output.cpp
  src/cli/forage_commands.cpp
  src/cli/organism_target.cpp
  src/cli/figure_output.cpp
  src/cli/serve_command.cpp
  src/cli/progress_line.cpp
  src/cli/manual_page.cpp
  src/cli/file_input.cpp
  src/cli/option_errors.cpp
  src/cli/output_file.cpp
  src/cli/interrupts.cpp
  src/cli/arguments.cpp)
target_link_libraries(forage PRIVATE forage_serve forage_viewer forage_run forage_store forage_figure forage_engine CLI11::CLI11)
# Plugins call forage's own functions (det:: math, the fitness parts) from the executable.
set_target_properties(forage PROPERTIES ENABLE_EXPORTS ON)

# The example plugin (examples/plugins/displacement/), built by the default build.
add_library(forage_displacement MODULE examples/plugins/displacement/displacement.cpp)
target_include_directories(forage_displacement PRIVATE ${CMAKE_SOURCE_DIR}/include
                           ${CMAKE_SOURCE_DIR}/src)
target_include_directories(forage_displacement SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR})
set_target_properties(forage_displacement PROPERTIES PREFIX "" OUTPUT_NAME displacement
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples/plugins/displacement)
# The example sensor set (examples/plugins/bearing/).
add_library(forage_bearing MODULE examples/plugins/bearing/bearing.cpp)
target_include_directories(forage_bearing PRIVATE ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src)
target_include_directories(forage_bearing SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR})
set_target_properties(forage_bearing PROPERTIES PREFIX "" OUTPUT_NAME bearing
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples/plugins/bearing)
# The example controller (examples/plugins/ctrnn-tanh/).
add_library(forage_ctrnn_tanh MODULE examples/plugins/ctrnn-tanh/ctrnn-tanh.cpp)
target_include_directories(forage_ctrnn_tanh PRIVATE ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src)
target_include_directories(forage_ctrnn_tanh SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR})
set_target_properties(forage_ctrnn_tanh PROPERTIES PREFIX "" OUTPUT_NAME ctrnn-tanh
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/examples/plugins/ctrnn-tanh)
# A plugin's file hash is what a store records and replay requires: the example plugins are
# built with the checkout's and the build's folders mapped away, so that the same source and
# compiler give the same bytes wherever they are built (docs/plugins.md).
foreach(plugin forage_displacement forage_bearing forage_ctrnn_tanh)
  target_compile_options(${plugin} PRIVATE -ffile-prefix-map=${CMAKE_SOURCE_DIR}=.
                         -ffile-prefix-map=${CMAKE_BINARY_DIR}=build)
endforeach()

# cmake --install BUILD --prefix P: the program, the shipped configs and descriptions, the man
# page and bash completion, in the places Debian's tools look for them.
include(GNUInstallDirs)
install(TARGETS forage RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY descriptions experiments DESTINATION ${CMAKE_INSTALL_DATADIR}/forage)
install(DIRECTORY examples/foragers DESTINATION ${CMAKE_INSTALL_DATADIR}/forage)
# The man page's reference sections come from the installed program's own help text
# (forage help --roff), and its paths name the prefix it is installed into.
install(CODE "
  execute_process(COMMAND \"$<TARGET_FILE:forage>\" help --roff
                  OUTPUT_VARIABLE reference RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR \"forage help --roff failed (\${status}): the man page cannot be made\")
  endif()
  file(READ \"${CMAKE_SOURCE_DIR}/man/forage.1.in\" page)
  string(REPLACE \"@REFERENCE@\" \"\${reference}\" page \"\${page}\")
  string(REPLACE \"@SHARE@\" \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/forage\" page \"\${page}\")
  string(REPLACE \"@DOC@\" \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DOCDIR}\" page \"\${page}\")
  set(man \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_MANDIR}/man1/forage.1\")
  message(STATUS \"Installing: \${man}\")
  file(WRITE \"\${man}\" \"\${page}\")
")
install(FILES completions/forage.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME forage)
# The plugin API: include/forage/plugin.h and the engine headers it includes (all of them, so
# that a plugin may use any engine type or function), under PREFIX/include/forage, found with
# `pkg-config --cflags forage-plugin`.
install(FILES include/forage/plugin.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/forage)
install(DIRECTORY src/engine DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/forage FILES_MATCHING
        PATTERN "*.h")
configure_file(cmake/forage-plugin.pc.in ${CMAKE_BINARY_DIR}/forage-plugin.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/forage-plugin.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)
install(DIRECTORY examples/plugins DESTINATION ${CMAKE_INSTALL_DATADIR}/forage)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs DESTINATION ${CMAKE_INSTALL_DOCDIR} FILES_MATCHING PATTERN "*.md")

# The Python module `forage` (docs/python.md): python/forage/ and the engine, store and run
# bound by Debian's pybind11 in src/python/, for Debian's own python3 (not another one that
# may come first on PATH). Built into BUILD/python/forage/, so that PYTHONPATH=BUILD/python
# imports it from the build tree, and installed into PREFIX/lib/python3.X/site-packages.
if(EXISTS /usr/bin/python3 AND NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)
set_target_properties(forage_engine forage_store forage_run PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Inside python3, libm is loaded before the module, so the dynamic linker binds libode's libm
# calls to glibc's CPU-dependent functions, not forage's: the module points libode's import
# slots at forage's definitions itself (src/python/ode_imports.h), and binds its own references
# to its own definitions (-Bsymbolic), so that those are forage's.
pybind11_add_module(forage_python MODULE src/python/module.cpp src/python/ode_imports.cpp)
target_link_libraries(forage_python PRIVATE forage_run forage_store forage_engine -Wl,-Bsymbolic)
set(FORAGE_PYTHON_DIR ${CMAKE_BINARY_DIR}/python/forage)
set_target_properties(forage_python PROPERTIES OUTPUT_NAME _forage
                      LIBRARY_OUTPUT_DIRECTORY ${FORAGE_PYTHON_DIR})
add_custom_command(TARGET forage_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_SOURCE_DIR}/python/forage/__init__.py
          ${FORAGE_PYTHON_DIR}/__init__.py)
set(FORAGE_PYTHON_INSTALL_DIR
    lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages/forage)
install(TARGETS forage_python LIBRARY DESTINATION ${FORAGE_PYTHON_INSTALL_DIR})
install(FILES python/forage/__init__.py DESTINATION ${FORAGE_PYTHON_INSTALL_DIR})

if(FORAGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FORAGE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
