# The comparison study (issue 8): strategies, shapers, metrics and the grid runner. Not part of
# the real-time core: it allocates, throws and uses threads freely.
find_package(Threads REQUIRED)

add_library(flatarm_compare STATIC
  shaper.cpp
  link_mode.cpp
  rigid.cpp
  strategy.cpp
  metrics.cpp
  plant.cpp
  study.cpp)
target_include_directories(flatarm_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flatarm_compare PUBLIC flatarm::flatarm flatarm::sim Threads::Threads PRIVATE flatarm_warnings)

# `flatarm compare` is src/cli/compare_command.cpp (the CLI globs its *.cpp; registered in
# src/cli/commands.cpp) and needs this library. The CLI directory is configured before this one.
if(TARGET flatarm_cli_lib)
  target_link_libraries(flatarm_cli_lib PRIVATE flatarm_compare)
endif()
