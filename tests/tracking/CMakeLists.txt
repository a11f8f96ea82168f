#Closed - loop tracking : the controller's design, the hold-aware sample, the sampled loop on the
#CVODE plant and the mismatch targets.
add_executable(tracking_grid tracking_grid.cpp)
    target_link_libraries(tracking_grid PRIVATE flatarm::sim flatarm::flatarm flatarm_warnings)
