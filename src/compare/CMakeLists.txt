# The comparison study behind `flatarm compare` (the CLI links it): strategies, shapers, metrics
# and the grid runner. Not part of the real-time core: it allocates, throws and uses threads freely.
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

