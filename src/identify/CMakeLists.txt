# flatarm identify: the excitation, the recording reader and the estimator (allocates, runs
# the CVODE plant; not part of the real-time core).

add_library(flatarm_identify STATIC
  experiment.cpp
  recording.cpp
  estimate.cpp)
target_include_directories(flatarm_identify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flatarm_identify PUBLIC flatarm::flatarm flatarm::sim PRIVATE flatarm_warnings)

# `flatarm identify` is src/cli/identify_command.cpp (the CLI globs its *.cpp; registered in
# src/cli/commands.cpp). The CLI directory is configured before this one.
if(TARGET flatarm_cli_lib)
  target_link_libraries(flatarm_cli_lib PRIVATE flatarm_identify)
endif()
