# The SymPy derivation of the inverse and of the paper's errata (tools/derivation/inverse.py).
# Debian's python3 with python3-sympy (tools/install-deps installs both).
find_program(FLATARM_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(FLATARM_SYSTEM_PYTHON)
  add_test(NAME derivation.sympy COMMAND ${FLATARM_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tools/derivation/inverse.py)
  set_tests_properties(derivation.sympy PROPERTIES LABELS derivation PASS_REGULAR_EXPRESSION
                                                   "derivation: [0-9]+ passed, 0 failed")
endif()
