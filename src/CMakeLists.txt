# The compiled components, one folder each, in dependency order. A new component is a folder with
# its own CMakeLists.txt, a FLATARM_BUILD_<NAME> option in the top-level CMakeLists.txt, a block
# here, its install rules in cmake/install.cmake and its tests' block in tests/CMakeLists.txt.
if(FLATARM_BUILD_SIM)
  add_subdirectory(sim)      # flatarm::sim: the CVODE reference plant
  add_subdirectory(compare)  # flatarm_compare: the comparison study (not installed)
  add_subdirectory(identify) # flatarm_identify: parameters from a recorded experiment (not installed)
endif()
if(FLATARM_BUILD_CAPI)
  add_subdirectory(capi)     # flatarm::c: the C interface
endif()
if(FLATARM_BUILD_CLI)
  add_subdirectory(urdf)     # flatarm_urdf: a chain from a URDF + joints TOML (urdfdom; not installed)
  add_subdirectory(cli)      # the `flatarm` executable (links sim and compare)
endif()
