# flatarm identify: parameter recovery from simulated recordings, the CLI's bad-data cases.
add_executable(identify_study study.cpp)
target_link_libraries(identify_study PRIVATE flatarm_identify flatarm_compare flatarm_warnings)
