# flatarm identify: the excitation, the recording reader and the estimator (allocates, runs
# the CVODE plant; not part of the real-time core).

add_library(flatarm_identify STATIC
  experiment.cpp
  recording.cpp
  estimate.cpp)
target_include_directories(flatarm_identify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flatarm_identify PUBLIC flatarm::flatarm flatarm::sim PRIVATE flatarm_warnings)
