# flatarm::batch: the header-only core for batch.hpp, with SLEEF's vectorised sin/cos when
# SLEEF is installed (libsleef-dev): it defines FLATARM_USE_SLEEF and links the library.
# Without SLEEF the target is the core alone and batch.hpp keeps its scalar double sin/cos.
if(TARGET flatarm_batch)
  return()
endif()
find_path(FLATARM_SLEEF_INCLUDE_DIR sleef.h)
find_library(FLATARM_SLEEF_LIBRARY sleef)
add_library(flatarm_batch INTERFACE)
add_library(flatarm::batch ALIAS flatarm_batch)
target_link_libraries(flatarm_batch INTERFACE flatarm::flatarm)
if(FLATARM_SLEEF_INCLUDE_DIR AND FLATARM_SLEEF_LIBRARY)
  target_include_directories(flatarm_batch SYSTEM INTERFACE ${FLATARM_SLEEF_INCLUDE_DIR})
  target_link_libraries(flatarm_batch INTERFACE ${FLATARM_SLEEF_LIBRARY})
  target_compile_definitions(flatarm_batch INTERFACE FLATARM_USE_SLEEF)
  message(STATUS "flatarm::batch: SLEEF ${FLATARM_SLEEF_LIBRARY}")
else()
  message(STATUS "flatarm::batch: SLEEF not found, scalar double sin/cos")
endif()
