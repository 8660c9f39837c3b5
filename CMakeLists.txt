cmake_minimum_required(VERSION 3.25)
project(forage VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Determinism contract (DESIGN.md): no fused multiply-add contraction and no fast-math on
# any target, because either changes result bits between machines and optimisation levels.
foreach(flag IN ITEMS -ffast-math -Ofast -funsafe-math-optimizations)
  string(FIND "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}" "${flag}" found)
  if(NOT found EQUAL -1)
    message(FATAL_ERROR "${flag} breaks forage's determinism contract; remove it from the flags")
  endif()
endforeach()
add_compile_options(-ffp-contract=off -fno-fast-math -Wall -Wextra -Wpedantic -Wshadow
                    -Wconversion -Wno-sign-conversion)

option(FORAGE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FORAGE_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
# ODE must be the shared library: forage's dRandInt overrides libode's only through dynamic
# symbol binding (ODE-NOTES.md); a start-up self-check refuses to simulate otherwise.
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(Threads REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)

# The default genome description is compiled into the binary so that `forage` works from
# any directory; the file in descriptions/ stays the one to read and edit.
set(FORAGE_DEFAULT_DESCRIPTION ${CMAKE_SOURCE_DIR}/descriptions/sims-walker.desc)
set(EMBEDDED_CPP ${CMAKE_BINARY_DIR}/generated/default_description.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${FORAGE_DEFAULT_DESCRIPTION} -DOUTPUT=${EMBEDDED_CPP}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_description.cmake
  DEPENDS ${FORAGE_DEFAULT_DESCRIPTION} ${CMAKE_SOURCE_DIR}/cmake/embed_description.cmake
  COMMENT "Embedding the default genome description")

add_library(forage_engine STATIC
  src/engine/util/status.cpp
  src/engine/util/number_format.cpp
  src/engine/util/text_checks.cpp
  src/engine/rng/philox_stream.cpp
  src/engine/rng/distributions.cpp
  src/engine/math/det_math.cpp
  src/engine/genome/neuron_type.cpp
  src/engine/genome/genome.cpp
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
  src/engine/genome/mutation_event.cpp
  src/engine/genome/mutation.cpp
  src/engine/genome/recombination.cpp
  src/engine/genome/growth.cpp
  src/engine/genome/genome_summary.cpp
  src/engine/brain/neuron_eval.cpp
  src/engine/brain/brain.cpp
  src/engine/fitness/fitness.cpp
  src/engine/sim/evaluation_spec.cpp
  src/engine/sim/ode_runtime.cpp
  src/engine/sim/creature.cpp
  src/engine/sim/evaluation.cpp
  src/engine/sim/worker_pool.cpp
  ${EMBEDDED_CPP})
target_include_directories(forage_engine PUBLIC ${CMAKE_SOURCE_DIR}/src ${RANDOM123_INCLUDE_DIR})
target_link_libraries(forage_engine PUBLIC PkgConfig::XXHASH PkgConfig::ODE Eigen3::Eigen Threads::Threads)

# The store layer arrives with the lineage store issue; the target exists so that the
# layering (cli -> store -> engine) is fixed from the start.
add_library(forage_store INTERFACE)
target_link_libraries(forage_store INTERFACE forage_engine)

add_executable(forage
  src/cli/main.cpp
  src/cli/genome_commands.cpp
  src/cli/eval_command.cpp
  src/cli/file_input.cpp)
target_link_libraries(forage PRIVATE forage_store forage_engine CLI11::CLI11)

if(FORAGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FORAGE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
