find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(forage_tests
  engine/rng/philox_stream_test.cpp
  engine/rng/distributions_test.cpp
  engine/math/det_math_test.cpp
  engine/genome/description_test.cpp
  engine/genome/description_errors_test.cpp
  engine/genome/genome_codec_test.cpp
  engine/genome/genome_decode_errors_test.cpp
  engine/genome/variation_test.cpp
  engine/genome/growth_test.cpp
  engine/genome/test_genomes.cpp
  engine/brain/neuron_eval_test.cpp
  engine/brain/brain_test.cpp
  engine/fitness/fitness_test.cpp
  engine/sim/evaluation_spec_test.cpp
  engine/sim/evaluation_test.cpp
  engine/evolve/experiment_config_test.cpp
  engine/evolve/selection_test.cpp
  engine/evolve/shipped_configs_test.cpp
  engine/forage/foraging_map_test.cpp
  engine/forage/knockout_test.cpp
  engine/util/text_checks_test.cpp
  store/store_test.cpp
  store/hardening_test.cpp)
target_include_directories(forage_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(forage_tests PRIVATE forage_store forage_engine GTest::gtest GTest::gtest_main)
target_compile_definitions(forage_tests PRIVATE FORAGE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(forage_tests DISCOVERY_TIMEOUT 60)

# The command line, end to end: run the built binary on good and bad inputs.
add_test(NAME cli_genome COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/genome_cli_test.sh
         $<TARGET_FILE:forage>)
add_test(NAME cli_eval COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/eval_cli_test.sh
         $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})
add_test(NAME cli_store COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/store_cli_test.sh $<TARGET_FILE:forage>)
add_test(NAME cli_replay COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/replay_cli_test.sh $<TARGET_FILE:forage>)
add_test(NAME cli_stages COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/stages_cli_test.sh $<TARGET_FILE:forage>)
add_test(NAME cli_forage COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/forage_cli_test.sh $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})
add_test(NAME cli_bad_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/bad_inputs_test.sh $<TARGET_FILE:forage> ${CMAKE_SOURCE_DIR})
