# Tests of the reproduction framework (reproduce/, reference_data/). They are Python scripts
# (unittest) run by /usr/bin/python3, Debian's interpreter with matplotlib and numpy, registered
# as plain CTest tests: no compiled code is involved.
#   label unit        the manifest covers the paper (a), the reference data are well formed (b),
#                     the report generator runs on a temporary directory (c), checks, plotting,
#                     the identifiability numerics (weighted median, interpolation, profile)
#   label paper-full  the outputs of the last `make reproduce` (full mode) against the published
#                     values; skipped (exit 77) when there is no current full run, so `make test`
#                     never needs a prior reproduce. Run it with `ctest -L paper-full` after
#                     `make reproduce`; FEMDEM_REQUIRE_REPRODUCE=1 turns the skip into a failure.
if(NOT DEFINED FEMDEM_PYTHON)
  set(FEMDEM_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with matplotlib and numpy")
endif()

foreach(t manifest reference_data compare report plotting identifiability flow_descriptions)
  add_test(NAME reproduce_${t}
           COMMAND ${FEMDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.py)
  set_tests_properties(reproduce_${t} PROPERTIES
    LABELS unit TIMEOUT 120 ENVIRONMENT "FEMDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
endforeach()

add_test(NAME reproduce_paper_full
         COMMAND ${FEMDEM_PYTHON} ${PROJECT_SOURCE_DIR}/reproduce/check_full_run.py
                 --output-dir ${PROJECT_SOURCE_DIR}/reproduce/output)
set_tests_properties(reproduce_paper_full PROPERTIES LABELS paper-full SKIP_RETURN_CODE 77)

# The Eindhoven wall experiment end to end in quick mode (about 30 s): model inputs against the
# reference data, every target judged, Figures 1-2 drawn (tests/reproduce/test_eindhoven_wall.py).
if(TARGET femdem)
  add_test(NAME reproduce_eindhoven_wall
           COMMAND ${FEMDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_eindhoven_wall.py
                   $<TARGET_FILE:femdem>)
  set_tests_properties(reproduce_eindhoven_wall PROPERTIES
    LABELS paper TIMEOUT 300 ENVIRONMENT "FEMDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
endif()

# Paper Section 3.1 (Figures 4-5): the bridge parametric driver in quick mode (about 30 s: 20
# static runs of the 529-triangle bridge), then its qualitative claims. The claims our model
# contradicts (C2: d not close to 1/E with the penalties fixed; C4: halving or doubling a
# penalty changes d by 15-20 %; C5: mu has no effect on bonded joints far from yield) are
# expected findings, explained in
# docs/bridge_parametric.md: the check fails if one disappears or a new one appears.
if(TARGET femdem)
  add_test(NAME bridge_parametric_quick
           COMMAND ${FEMDEM_PYTHON} ${PROJECT_SOURCE_DIR}/reproduce/drivers/bridge_parametric.py
                   --mode quick --femdem $<TARGET_FILE:femdem>
                   --results ${CMAKE_CURRENT_BINARY_DIR}/bridge_parametric/results.json
                   --work-dir ${CMAKE_CURRENT_BINARY_DIR}/bridge_parametric/work)
  set_tests_properties(bridge_parametric_quick PROPERTIES
    LABELS paper TIMEOUT 300 FIXTURES_SETUP bridge_parametric_results)
  add_test(NAME bridge_parametric_claims
           COMMAND ${FEMDEM_PYTHON} ${PROJECT_SOURCE_DIR}/reproduce/checks/bridge_parametric_claims.py
                   ${CMAKE_CURRENT_BINARY_DIR}/bridge_parametric/results.json
                   --expect-findings C2,C4,C5)
  set_tests_properties(bridge_parametric_claims PROPERTIES
    LABELS paper FIXTURES_REQUIRED bridge_parametric_results)
endif()

# Identifiability of E and rho from the bridge displacements (issue 6, NOTES item 5): the driver
# in quick mode (the three static readings, about 70 solver runs and 6 small Ceres problems,
# 20-40 s), then its claims (reproduce/checks/bridge_identifiability_claims.py: G1-G5 about the
# paper's setting, V1-V4 verification of the experiment). T1, NOTES item 5's expectation that
# the authors' top load separates E and rho, is an expected finding (it does not:
# docs/bridge_identifiability.md): the check fails if it disappears or a new one appears.
if(TARGET femdem)
  add_test(NAME bridge_identifiability_quick
           COMMAND ${FEMDEM_PYTHON} ${PROJECT_SOURCE_DIR}/reproduce/drivers/bridge_identifiability.py
                   --mode quick --femdem $<TARGET_FILE:femdem>
                   --results ${CMAKE_CURRENT_BINARY_DIR}/bridge_identifiability/results.json
                   --work-dir ${CMAKE_CURRENT_BINARY_DIR}/bridge_identifiability/work)
  set_tests_properties(bridge_identifiability_quick PROPERTIES
    LABELS paper TIMEOUT 300 FIXTURES_SETUP bridge_identifiability_results)
  add_test(NAME bridge_identifiability_claims
           COMMAND ${FEMDEM_PYTHON} ${PROJECT_SOURCE_DIR}/reproduce/checks/bridge_identifiability_claims.py
                   ${CMAKE_CURRENT_BINARY_DIR}/bridge_identifiability/results.json
                   --expect-findings T1)
  set_tests_properties(bridge_identifiability_claims PROPERTIES
    LABELS paper FIXTURES_REQUIRED bridge_identifiability_results)
endif()

# Paper Sections 3.2-3.3 (Table 3, Figures 6-8): the bridge identification in quick mode (GA of
# 5 generations for both structure variants and both noise readings, 2 Monte-Carlo replicates;
# about 35 s of CPU, 5.5 min wall at a load average of 16): noise-free recovery within 0.1 %,
# fixed-seed errors within their 95 % intervals, inputs, figures
# (tests/reproduce/test_bridge_identification.py).
if(TARGET femdem)
  add_test(NAME reproduce_bridge_identification
           COMMAND ${FEMDEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_bridge_identification.py
                   $<TARGET_FILE:femdem>)
  set_tests_properties(reproduce_bridge_identification PROPERTIES
    LABELS paper TIMEOUT 900 ENVIRONMENT "FEMDEM_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
endif()
