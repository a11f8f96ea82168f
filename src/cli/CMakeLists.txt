# The `flatarm` command line. Everything lives in flatarm_cli_lib so tests and fuzzers can call
# flatarm::cli::run() in-process; the executable is a one-line main.
find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(Threads REQUIRED)

# Numbers, CSV, atomic output files, bounded text files and the parameter files (TOML, --set):
# what every command shares, and all the parameter fuzzer needs (fuzz/), so that it builds
# without the commands.
add_library(flatarm_cli_io STATIC
  number.cpp
  csv.cpp
  output_file.cpp
  text_file.cpp
  params_io.cpp)
target_include_directories(flatarm_cli_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flatarm_cli_io
  PUBLIC flatarm::flatarm CLI11::CLI11
  PRIVATE tomlplusplus::tomlplusplus flatarm_warnings)

# A new subcommand is a new file here plus its line in commands.cpp.
add_library(flatarm_cli_lib STATIC
  commands.cpp
  run.cpp
  params_command.cpp
  plan_options.cpp
  limit_options.cpp
  plan_limits.cpp
  plan_command.cpp
  simulate_command.cpp
  compare_command.cpp
  identify_command.cpp
  encoder_options.cpp
  chain_plan.cpp
  chain_simulate.cpp)
target_include_directories(flatarm_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flatarm_cli_lib
  PUBLIC flatarm::flatarm flatarm_cli_io CLI11::CLI11 Threads::Threads
  PRIVATE tomlplusplus::tomlplusplus flatarm_warnings
          flatarm::sim      # flatarm simulate
          flatarm_compare   # flatarm compare
          flatarm_identify  # flatarm identify
          flatarm_urdf)     # flatarm plan --robot
target_compile_definitions(flatarm_cli_lib PUBLIC FLATARM_VERSION="${PROJECT_VERSION}")

add_executable(flatarm_cli main.cpp)
set_target_properties(flatarm_cli PROPERTIES OUTPUT_NAME flatarm)
target_link_libraries(flatarm_cli PRIVATE flatarm_cli_lib flatarm_warnings)
