# The `flatarm` command line. Everything lives in flatarm_cli_lib so tests and fuzzers can call
# flatarm::cli::run() in-process; the executable is a one-line main.
find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(Threads REQUIRED)

# Every .cpp here but main.cpp: a new subcommand is a new file (plus its line in commands.cpp).
file(GLOB _cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM _cli_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(flatarm_cli_lib STATIC ${_cli_sources})
target_include_directories(flatarm_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flatarm_cli_lib
  PUBLIC flatarm::flatarm CLI11::CLI11 Threads::Threads
  PRIVATE tomlplusplus::tomlplusplus flatarm_warnings)
target_link_libraries(flatarm_cli_lib PRIVATE flatarm_sim)  # flatarm simulate
target_link_libraries(flatarm_cli_lib PRIVATE flatarm_urdf)  # flatarm plan --robot
target_compile_definitions(flatarm_cli_lib PUBLIC FLATARM_VERSION="${PROJECT_VERSION}")

add_executable(flatarm_cli main.cpp)
set_target_properties(flatarm_cli PROPERTIES OUTPUT_NAME flatarm)
target_link_libraries(flatarm_cli PRIVATE flatarm_cli_lib flatarm_warnings)
