# flatarm_urdf: a robot from a URDF (urdfdom, Debian's liburdfdom-dev) and its joints' elastic
# and motor constants from TOML, as the header-only core's ChainDescription. Only this library
# depends on urdfdom; the core does not.
find_package(urdfdom CONFIG REQUIRED)
find_package(tomlplusplus REQUIRED)

add_library(flatarm_urdf STATIC robot.cpp joints_toml.cpp)
add_library(flatarm::urdf ALIAS flatarm_urdf)
target_include_directories(flatarm_urdf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flatarm_urdf PUBLIC flatarm::flatarm
                      PRIVATE urdfdom::urdfdom_model tomlplusplus::tomlplusplus flatarm_warnings)
target_compile_features(flatarm_urdf PUBLIC cxx_std_17)
