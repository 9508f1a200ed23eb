# Python tests of the workflow (workflow/pipeline, workflow/studies, workflow/scripts) and of tools/: every
# tests/python/test_<name>.py is the CTest test python_<name> (so a study's test needs no line here). They
# need numpy and scipy, which Debian's python3 has with python3-numpy and python3-scipy (the interpreter
# that runs Snakemake, /usr/bin/python3); a python3 found earlier on the PATH (a pyenv shim, a venv) may
# lack them.
#   test_deps              nothing a rule's script imports from the workflow is hidden from Snakemake
#                          (a dry run of the ci profile)
#   test_bunker_size       checks fidelity.design.fill_height() against the simulator's own refusal of a
#                          bunker too low for its fill (needs the simulator: EXITFLOW)
#   test_profile_times     tools/profile_times.py on a synthetic Snakemake log
#   test_estimate_profile  tools/estimate_profile.py on a synthetic dry run
find_program(EXITFLOW_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(EXITFLOW_PYTHON3 NAMES python3)
file(GLOB _python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(_test IN LISTS _python_tests)
  get_filename_component(_module ${_test} NAME_WE)
  string(REGEX REPLACE "^test_" "python_" _name ${_module})
  add_test(NAME ${_name}
           COMMAND ${EXITFLOW_PYTHON3} -m unittest -v ${_module}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
set_tests_properties(python_bunker_size PROPERTIES ENVIRONMENT "EXITFLOW=$<TARGET_FILE:exitflow>")
