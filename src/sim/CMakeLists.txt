# flatarm::sim, the reference simulator: CVODE from Debian's libsundials-dev 6.4 (its
# SUNDIALS::cvode target carries the serial vector, dense matrix and dense solver too).
# Only this library depends on SUNDIALS; the header-only flatarm::flatarm does not.
find_package(SUNDIALS 6.4 CONFIG REQUIRED COMPONENTS cvode)

add_library(flatarm_sim STATIC
  input.cpp
  options.cpp
  plant.cpp
  friction.cpp
  cvode_session.cpp
  simulate.cpp
  chain_dynamics.cpp
  chain_model.cpp
  chain_plant.cpp
  sampled.cpp)
add_library(flatarm::sim ALIAS flatarm_sim)
set_target_properties(flatarm_sim PROPERTIES EXPORT_NAME sim)
# SUNDIALS stays private, but a static library passes it on to the link: the installed package
# finds it again (cmake/flatarmConfig.cmake.in).
target_link_libraries(flatarm_sim PUBLIC flatarm::flatarm PRIVATE SUNDIALS::cvode $<BUILD_INTERFACE:flatarm_warnings>)
target_compile_features(flatarm_sim PUBLIC cxx_std_17)
