cmake_minimum_required(VERSION 3.25)
# Runs `flatarm_bench --quick --json JSON` and checks the object: every required key present
# with a number (JSON has no NaN or infinity: the bench writes a non-finite value as null,
# which fails here), the build description present as strings, nothing but numbers and
# strings. NULLABLE (comma-separated keys) may be null: the simulator's figures when the bench
# was built without it.
# Usage: cmake -DBENCH=<flatarm_bench> -DJSON=<file> [-DNULLABLE=k1,k2] -P check_bench_json.cmake
file(REMOVE ${JSON})
execute_process(COMMAND ${BENCH} --quick --json ${JSON} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "flatarm_bench --quick failed (${rc}):\n${out}\n${err}")
endif()
string(REPLACE "," ";" nullable "${NULLABLE}")
file(READ ${JSON} doc)
string(JSON type ERROR_VARIABLE bad TYPE "${doc}")
if(bad OR NOT type STREQUAL "OBJECT")
  message(FATAL_ERROR "not a JSON object: ${bad}\n${doc}")
endif()

set(numbers sample_double_median_ns sample_double_p999_ns sample_double_max_ns sample_float_median_ns
            floor_median_ns sample_over_floor plan_median_ns batch_double_ns_per_sample
            batch_float_ns_per_sample simulate_paper_ms
            chain1_sample_ns chain2_sample_ns chain6_sample_ns chain6_float_sample_ns kdl6_rne_ns)
set(strings compiler flags cpu_model)
foreach(key IN LISTS numbers strings)
  string(JSON t ERROR_VARIABLE missing TYPE "${doc}" ${key})
  if(missing)
    message(FATAL_ERROR "key ${key} missing")
  endif()
  if(t STREQUAL "NULL" AND key IN_LIST nullable)
    message(STATUS "${key} is null (built without the simulator)")
  elseif(key IN_LIST numbers AND NOT t STREQUAL "NUMBER")
    message(FATAL_ERROR "${key} is ${t}, not a number (null means the bench measured nothing finite)")
  endif()
  if(key IN_LIST strings AND NOT t STREQUAL "STRING")
    message(FATAL_ERROR "${key} is ${t}, not a string")
  endif()
endforeach()

# Every member: a number or a string; positive where it is a time or a ratio of times.
string(JSON n LENGTH "${doc}")
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON key MEMBER "${doc}" ${i})
  string(JSON t TYPE "${doc}" ${key})
  if(t STREQUAL "NUMBER")
    string(JSON v GET "${doc}" ${key})
    if(key MATCHES "(_ms|_per_sample|over_floor|speedup)$" AND NOT v GREATER 0)
      message(FATAL_ERROR "${key} = ${v} is not positive")
    endif()
  elseif(NOT t STREQUAL "STRING" AND NOT (t STREQUAL "NULL" AND key IN_LIST nullable))
    message(FATAL_ERROR "${key} is ${t}: only numbers and strings are allowed")
  endif()
endforeach()
message(STATUS "flatarm_bench --quick: ${n} keys, the required ones present, every number finite")
