# The C interface (include/flatarm/c/flatarm.h) as a static library, built the way firmware
# builds it: no exceptions, no RTTI.
add_library(flatarm_c STATIC flatarm_c.cpp tracker_c.cpp)
add_library(flatarm::c ALIAS flatarm_c)
target_link_libraries(flatarm_c PUBLIC flatarm::flatarm PRIVATE flatarm_warnings)
target_compile_options(flatarm_c PRIVATE -fno-exceptions -fno-rtti)
