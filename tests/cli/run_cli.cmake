# Runs ${EXE} with the '|'-separated ${ARGS} and checks the real exit status against ${STATUS},
# stdout against the regex ${STDOUT}, stderr against ${STDERR}, and the number of stdout lines
# against ${LINES} (each check only when given). SHELL_REDIRECT sends stdout to that file
# through /bin/sh instead (e.g. /dev/full for a write failure).
string(REPLACE "|" ";" args "${ARGS}")
if(SHELL_REDIRECT)
  list(JOIN args " " joined)
  execute_process(COMMAND /bin/sh -c "exec \"${EXE}\" ${joined} > ${SHELL_REDIRECT}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
else()
  execute_process(COMMAND ${EXE} ${args} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
endif()
set(shown "flatarm ${args}\nstatus: ${status}\nstderr: ${err}")
if(NOT status STREQUAL "${STATUS}")
  message(FATAL_ERROR "expected status ${STATUS}\n${shown}")
endif()
if(NOT "${STDOUT}" STREQUAL "" AND NOT out MATCHES "${STDOUT}")
  message(FATAL_ERROR "stdout does not match '${STDOUT}'\n${shown}")
endif()
if(NOT "${STDERR}" STREQUAL "" AND NOT err MATCHES "${STDERR}")
  message(FATAL_ERROR "stderr does not match '${STDERR}'\n${shown}")
endif()
if(NOT "${LINES}" STREQUAL "")
  string(REGEX MATCHALL "\n" newlines "${out}")
  list(LENGTH newlines n)
  if(NOT n EQUAL LINES)
    message(FATAL_ERROR "expected ${LINES} lines, got ${n}\n${shown}")
  endif()
endif()
