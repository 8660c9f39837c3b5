find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(forage_tests
  engine/rng/philox_stream_test.cpp
  engine/rng/distributions_test.cpp
  engine/math/det_math_test.cpp
  engine/genome/description_test.cpp
  engine/genome/description_errors_test.cpp
  engine/genome/ctrnn_genome_test.cpp
  engine/genome/genome_codec_test.cpp
  engine/genome/genome_decode_errors_test.cpp
  engine/genome/variation_test.cpp
  engine/genome/growth_test.cpp
  engine/genome/test_genomes.cpp
  engine/brain/neuron_eval_test.cpp
  engine/brain/sims_controller_test.cpp
  engine/brain/ctrnn_controller_test.cpp
  engine/fitness/fitness_test.cpp
  engine/sim/evaluation_spec_test.cpp
  engine/sim/evaluation_test.cpp
  engine/sim/activation_test.cpp
  engine/sim/evaluation_codec_test.cpp
  engine/evolve/experiment_config_test.cpp
  engine/evolve/selection_test.cpp
  engine/evolve/invalid_redraw_test.cpp
  engine/evolve/shipped_configs_test.cpp
  engine/forage/foraging_map_test.cpp
  engine/forage/knockout_test.cpp
  engine/forage/steering_assay_test.cpp
  engine/sim/finished_jobs_test.cpp
  engine/world/world_test.cpp
  engine/world/world_ecology_test.cpp
  engine/world/world_epoch_codec_test.cpp
  engine/util/text_checks_test.cpp
  engine/util/status_test.cpp
  engine/util/named_enum_test.cpp
  engine/util/config_schema_test.cpp
  engine/evolve/organism_id_test.cpp
  figure/axis_ticks_test.cpp
  figure/figure_test.cpp
  figure/plots_test.cpp
  serve/html_test.cpp
  viewer/evaluation_recording_test.cpp
  engine/plugin/registry_test.cpp
  store/store_test.cpp
  store/genome_rows_test.cpp
  store/world_store_test.cpp
  store/short_checkpoints_test.cpp
  store/table_catalogue_test.cpp
  store/hardening_test.cpp
  store/store_creation_test.cpp
  store/scratch_folder.cpp
  run/divergence_test.cpp
  run/measurements_test.cpp
  run/world_batch_test.cpp
  engine/sim/build_fingerprint_test.cpp)
target_include_directories(forage_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(forage_tests PRIVATE forage_serve forage_viewer forage_run forage_store forage_figure forage_engine GTest::gtest GTest::gtest_main)
target_compile_definitions(forage_tests PRIVATE FORAGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(forage_tests DISCOVERY_TIMEOUT 60)

# Results independent of the CPU's libm variant (docs/determinism.md).
add_executable(libm_variant_probe engine/math/libm_variant_probe.cpp)
target_link_libraries(libm_variant_probe PRIVATE forage_engine)
add_test(NAME libm_variants COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/engine/math/libm_variants_test.sh
         $<TARGET_FILE:forage> $<TARGET_FILE:libm_variant_probe>)
# Dependencies point down only; only the store reaches its database handle.
add_test(NAME layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build/layers_test.sh ${CMAKE_SOURCE_DIR})
add_test(NAME design_paths COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build/design_paths_test.sh ${CMAKE_SOURCE_DIR})
# Nothing on the result path reaches a CPU-dependent libm function (libode's imports, our code).
add_test(NAME libm_imports COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build/libm_imports_test.sh
         ${CMAKE_SOURCE_DIR} $<TARGET_FILE:forage>)
# Build flags cannot change results: a -march=native -mfma -O3 build of the engine agrees.
add_executable(golden_probe engine/sim/golden_probe.cpp)
target_link_libraries(golden_probe PRIVATE forage_engine)
add_test(NAME native_flags COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build/native_flags_test.sh
         ${CMAKE_SOURCE_DIR} $<TARGET_FILE:forage> $<TARGET_FILE:golden_probe>)
set_tests_properties(native_flags PROPERTIES TIMEOUT 900 COST 1000)
# The golden trajectories once more under the most restrictive libm variant: CI runs them
# both unpinned (above) and pinned.
add_test(NAME golden_pinned_libm
         COMMAND forage_tests --gtest_filter=Golden*:DetMath*:LibmInterposition*:BuildFingerprint*:OdeRuntime*)
set_tests_properties(golden_pinned_libm PROPERTIES
  ENVIRONMENT "GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4,-AVX")

# Plugins end to end: the example plugin from the build tree, and two that must be refused.
add_library(bad_abi_plugin MODULE run/bad_abi_plugin.cpp)
target_include_directories(bad_abi_plugin PRIVATE ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src)
target_include_directories(bad_abi_plugin SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR})
add_library(not_a_plugin MODULE run/not_a_plugin.cpp)
add_library(ring_placement_plugin MODULE run/ring_placement_plugin.cpp)
target_include_directories(ring_placement_plugin PRIVATE ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src)
target_include_directories(ring_placement_plugin SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR} ${RANDOM123_INCLUDE_DIR})
add_library(ring_copy_plugin MODULE run/ring_placement_plugin.cpp)
target_include_directories(ring_copy_plugin PRIVATE ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src)
target_include_directories(ring_copy_plugin SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR} ${RANDOM123_INCLUDE_DIR})
target_compile_definitions(ring_copy_plugin PRIVATE RING_PLUGIN_NAME="ring-copy")
foreach(way 1 2 3)
  add_library(misbehaving_plugin_${way} MODULE run/misbehaving_plugin.cpp)
  target_include_directories(misbehaving_plugin_${way} PRIVATE ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src)
  target_include_directories(misbehaving_plugin_${way} SYSTEM PRIVATE ${EIGEN3_INCLUDE_DIR})
  target_compile_definitions(misbehaving_plugin_${way} PRIVATE MISBEHAVE=${way})
endforeach()
add_test(NAME cli_plugins COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/plugin_cli_test.sh
         $<TARGET_FILE:forage> $<TARGET_FILE:forage_displacement> $<TARGET_FILE:bad_abi_plugin>
         $<TARGET_FILE:not_a_plugin> $<TARGET_FILE:ring_placement_plugin>
         $<TARGET_FILE:ring_copy_plugin> $<TARGET_FILE:misbehaving_plugin_1>
         $<TARGET_FILE:misbehaving_plugin_2> $<TARGET_FILE:misbehaving_plugin_3>
         $<TARGET_FILE:forage_bearing>)

add_test(NAME cli_world_plugin COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/world_plugin_test.sh
         $<TARGET_FILE:forage> $<TARGET_FILE:forage_bearing> ${CMAKE_SOURCE_DIR})

add_test(NAME cli_ctrnn COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/ctrnn_cli_test.sh
         $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})

find_program(MPIRUN mpirun)
if(MPIRUN AND MPI_CXX_FOUND)
  add_test(NAME scale_out COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scale/scale_out_test.sh
           $<TARGET_FILE:forage>)
  set_tests_properties(scale_out PROPERTIES RUN_SERIAL TRUE)
  add_test(NAME cli_world_batch COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/world_batch_test.sh
           $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR} mpi)
  set_tests_properties(cli_world_batch PROPERTIES RUN_SERIAL TRUE)
else()
  add_test(NAME cli_world_batch COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/world_batch_test.sh
           $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})
endif()

add_test(NAME config_keys_doc COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/config_keys_doc_test.sh
         $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})

# The command line, end to end: run the built binary on good and bad inputs.
add_test(NAME cli_genome COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/genome_cli_test.sh
         $<TARGET_FILE:forage>)
add_test(NAME cli_eval COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/eval_cli_test.sh
         $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})
add_test(NAME serve COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/serve/serve_test.sh $<TARGET_FILE:forage>)
add_test(NAME cli_store COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/store_cli_test.sh $<TARGET_FILE:forage>)
add_test(NAME cli_replay COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/replay_cli_test.sh $<TARGET_FILE:forage>)
add_test(NAME cli_stages COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/stages_cli_test.sh $<TARGET_FILE:forage>)
add_test(NAME cli_watch COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/watch_test.sh $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})
add_test(NAME cli_sql_cookbook COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sql_cookbook_test.sh $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})
add_test(NAME install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build/install_test.sh ${CMAKE_BINARY_DIR})
# The Python module (docs/python.md), from the build tree, compared with the forage command.
add_test(NAME python COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
         ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(python PROPERTIES ENVIRONMENT
  "PYTHONPATH=${CMAKE_BINARY_DIR}/python;FORAGE_CLI=$<TARGET_FILE:forage>;PYTHONDONTWRITEBYTECODE=1")
add_test(NAME plugin_install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build/plugin_install_test.sh ${CMAKE_BINARY_DIR})
add_test(NAME cli_figures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/figures_test.sh $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})
add_test(NAME cli_command_line COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/command_line_test.sh $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})
add_test(NAME cli_best_organism COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/best_organism_test.sh $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})
add_test(NAME cli_foragers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/foragers_test.sh $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})
add_test(NAME cli_forage COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/forage_cli_test.sh $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})
add_test(NAME cli_attack COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/attack_test.sh $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})
add_test(NAME cli_kept_work COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/kept_work_test.sh $<TARGET_FILE:forage>)
add_test(NAME cli_bad_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_inputs_test.sh $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})
add_test(NAME cli_world COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/world_cli_test.sh $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})
add_test(NAME cli_world_contest COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/world_contest_test.sh $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})
