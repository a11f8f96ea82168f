# Compiled parts: one folder per component, each with its own CMakeLists.txt.
file(GLOB _parts LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _parts)
# The simulator comes before the CLI that links it.
list(REMOVE_ITEM _parts sim)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sim/CMakeLists.txt)
  add_subdirectory(sim)
endif()
foreach(_part IN LISTS _parts)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${_part}/CMakeLists.txt)
    add_subdirectory(${_part})
  endif()
endforeach()
