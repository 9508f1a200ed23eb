# Python tests of the workflow's scripts (workflow/scripts/*.py). They need numpy and scipy, which
# Debian's python3 has with python3-numpy and python3-scipy (the interpreter that runs Snakemake,
# /usr/bin/python3); a python3 found earlier on the PATH (a pyenv shim, a venv) may lack them.
find_program(EXITFLOW_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(EXITFLOW_PYTHON3 NAMES python3)
add_test(NAME python_clogging
         COMMAND ${EXITFLOW_PYTHON3} -m unittest -v test_clogging
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# The profiles as overlays of config/base.yaml (workflow/pipeline/config.py).
add_test(NAME python_pipeline_config
         COMMAND ${EXITFLOW_PYTHON3} -m unittest -v test_pipeline_config
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# Nothing a rule's script imports from the workflow is hidden from Snakemake (a dry run of the ci profile).
add_test(NAME python_deps
         COMMAND ${EXITFLOW_PYTHON3} -m unittest -v test_deps
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# The study of Helbing's room (workflow/studies/helbing.py): runs and verdict.
add_test(NAME python_helbing
         COMMAND ${EXITFLOW_PYTHON3} -m unittest -v test_helbing
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# TeX output of the workflow's library (workflow/pipeline/tex.py): numbers by their size.
add_test(NAME python_pipeline_tex
         COMMAND ${EXITFLOW_PYTHON3} -m unittest -v test_pipeline_tex
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python_sweeps
         COMMAND ${EXITFLOW_PYTHON3} -m unittest -v test_sweeps
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python_pedflow
         COMMAND ${EXITFLOW_PYTHON3} -m unittest -v test_pedflow
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python_claims
         COMMAND ${EXITFLOW_PYTHON3} -m unittest -v test_claims
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# The bunker-size study and the sensitivity table (workflow/scripts/bunker_size.py, sensitivity.py,
# fidelity_design.py); test_bunker_size checks fidelity_design.fill_height() against the simulator's
# own refusal of a bunker too low for its fill.
add_test(NAME python_bunker_size
         COMMAND ${EXITFLOW_PYTHON3} -m unittest -v test_bunker_size
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_bunker_size PROPERTIES ENVIRONMENT "EXITFLOW=$<TARGET_FILE:exitflow>")
add_test(NAME python_sensitivity
         COMMAND ${EXITFLOW_PYTHON3} -m unittest -v test_sensitivity
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python_conclusions
         COMMAND ${EXITFLOW_PYTHON3} -m unittest -v test_conclusions
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python_timestep_choice
         COMMAND ${EXITFLOW_PYTHON3} -m unittest -v test_timestep_choice
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python_clog_breaker
         COMMAND ${EXITFLOW_PYTHON3} -m unittest -v test_clog_breaker
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# tools/profile_times.py (where a profile's time went, from Snakemake's log) on a synthetic log.
add_test(NAME python_profile_times
         COMMAND ${EXITFLOW_PYTHON3} -m unittest -v test_profile_times
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# tools/estimate_profile.py (a profile's simulation time from a sample of its runs) on a synthetic dry run.
add_test(NAME python_estimate_profile
         COMMAND ${EXITFLOW_PYTHON3} -m unittest -v test_estimate_profile
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
