# The C interface (include/flatarm/c/flatarm.h) as a static library, built the way firmware
# builds it: no exceptions, no RTTI. Needs nothing but the core (no SUNDIALS, no CLI).
add_library(flatarm_c STATIC flatarm_c.cpp tracker_c.cpp)
add_library(flatarm::c ALIAS flatarm_c)
set_target_properties(flatarm_c PROPERTIES EXPORT_NAME c)
target_link_libraries(flatarm_c PUBLIC flatarm::flatarm PRIVATE $<BUILD_INTERFACE:flatarm_warnings>)
target_compile_options(flatarm_c PRIVATE -fno-exceptions -fno-rtti)
