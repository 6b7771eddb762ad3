find_package(GTest REQUIRED)
include(GoogleTest)
# Tests mirror sources: tests/<folder>/<sub>/<file>_test.cpp. One test program per folder
# holding tests, named test_<folder>_<sub> (e.g. test_estimator_preintegration).
file(GLOB_RECURSE GF_ALL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
set(GF_TEST_DIRS "")
foreach(t ${GF_ALL_TESTS})
  get_filename_component(d ${t} DIRECTORY)
  list(APPEND GF_TEST_DIRS ${d})
endforeach()
list(REMOVE_DUPLICATES GF_TEST_DIRS)
foreach(d ${GF_TEST_DIRS})
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${d})
  string(REPLACE "/" "_" name "test_${rel}")
  file(GLOB srcs CONFIGURE_DEPENDS ${d}/*_test.cpp)
  if(rel MATCHES "^interop" AND NOT TARGET gf_ros)
    continue()  # interop tests need their optional library (GF_BUILD_ROS)
  endif()
  add_executable(${name} ${srcs})
  string(REGEX REPLACE "/.*" "" top "${rel}")
  if(top STREQUAL "estimator")
    target_link_libraries(${name} PRIVATE gf_estimator GTest::gtest GTest::gtest_main)
  elseif(top STREQUAL "interop")
    target_link_libraries(${name} PRIVATE gf_ros gf_sim GTest::gtest GTest::gtest_main)
  elseif(top STREQUAL "sim")
    target_link_libraries(${name} PRIVATE gf_sim GTest::gtest GTest::gtest_main)
  else()
    target_link_libraries(${name} PRIVATE gf_scenarios GTest::gtest GTest::gtest_main)
  endif()
  target_link_libraries(${name} PRIVATE GTest::gmock)
  target_compile_definitions(${name} PRIVATE GF_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}" GF_TEST_HAVE_GMOCK=1)
  # One precompiled header per library the tests link (same flags), reused by the others.
  if(GF_PCH AND DEFINED GF_TEST_PCH_${top})
    target_precompile_headers(${name} REUSE_FROM ${GF_TEST_PCH_${top}})
  else()
    gf_precompile(${name} <gtest/gtest.h>)
    set(GF_TEST_PCH_${top} ${name})
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 120)
endforeach()

# Scenario tests: the quick variant of every gating scenario (label `scenario`, default CI);
# full-size versions under label `scenario_full` (under `scenario` for `ci_variant: full`). A scenario with `gating: false` is run only
# by `groundfusion suite` (its summary shows the result).
file(GLOB GF_SCENARIO_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenarios/*.yaml)
foreach(f ${GF_SCENARIO_FILES})
  # gating / ci_variant are read from the file: editing it must re-run the configuration.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${f})
  get_filename_component(sname ${f} NAME_WE)
  file(STRINGS ${f} gating_line REGEX "^gating:[ ]*false")
  if(gating_line)
    continue()
  endif()
  # `ci_variant: full`: the quick variant is no faithful replica, the default CI gates the full run.
  file(STRINGS ${f} full_line REGEX "^ci_variant:[ ]*full")
  set(full_label scenario_full)
  if(full_line)
    set(full_label scenario)
  else()
    add_test(NAME scenario.${sname}.quick
             COMMAND groundfusion run ${f} --quick --quiet --require-all --out ${CMAKE_BINARY_DIR}/runs/${sname}-quick)
    set_tests_properties(scenario.${sname}.quick PROPERTIES LABELS scenario TIMEOUT 1200
                         ENVIRONMENT "GF_DATA_DIR=${CMAKE_SOURCE_DIR}")
  endif()
  add_test(NAME scenario.${sname}.full
           COMMAND groundfusion run ${f} --quiet --require-all --out ${CMAKE_BINARY_DIR}/runs/${sname})
  set_tests_properties(scenario.${sname}.full PROPERTIES LABELS ${full_label} TIMEOUT 3600
                       ENVIRONMENT "GF_DATA_DIR=${CMAKE_SOURCE_DIR}")
endforeach()

# Record -> replay gives a bit-identical estimate; CLI exit codes 0/1/2 (label `scenario`).
add_test(NAME scenario.replay_identical
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/replay_identical.sh $<TARGET_FILE:groundfusion>
                 ${CMAKE_SOURCE_DIR}/scenarios/office3.yaml ${CMAKE_BINARY_DIR}/runs/replay_identical)
set_tests_properties(scenario.replay_identical PROPERTIES LABELS scenario TIMEOUT 1200
                     ENVIRONMENT "GF_DATA_DIR=${CMAKE_SOURCE_DIR}")

# Invalid worlds: a physical fault without effect and a route into a column exit 2 (`check` and
# `run`), the corrected files are valid (label `scenario`, ~20 s).
add_test(NAME scenario.invalid_runs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/invalid_runs.sh $<TARGET_FILE:groundfusion>
                 ${CMAKE_BINARY_DIR}/runs/invalid_runs)
set_tests_properties(scenario.invalid_runs PROPERTIES LABELS scenario TIMEOUT 600
                     ENVIRONMENT "GF_DATA_DIR=${CMAKE_SOURCE_DIR}")

# Sweeps on a real one-node Slurm cluster (#32): a 4-shard array + merge equals the unsharded
# sweep, and a cancelled task's rerun completes the merge (label `cluster`, ~1-2 min; in the
# default CI, tools/run_tests.sh). Skipped (77) without root or the slurm-wlm/munge packages.
add_test(NAME cluster.slurm_sweep
         COMMAND bash ${CMAKE_SOURCE_DIR}/tools/slurm_test.sh $<TARGET_FILE:groundfusion>
                 ${CMAKE_BINARY_DIR}/runs/slurm_test)
set_tests_properties(cluster.slurm_sweep PROPERTIES LABELS cluster TIMEOUT 900 SKIP_RETURN_CODE 77
                     ENVIRONMENT "GF_DATA_DIR=${CMAKE_SOURCE_DIR}")

# Monte-Carlo gates (label `montecarlo`, not in the default CI; hours on 2 cores): every
# scenario at full size on 10 seeds; a gating scenario must pass on >= 9 of them.
add_test(NAME montecarlo.full
         COMMAND groundfusion suite ${CMAKE_SOURCE_DIR}/scenarios --seeds 10 --jobs 2
                 --out ${CMAKE_BINARY_DIR}/runs/montecarlo)
set_tests_properties(montecarlo.full PROPERTIES LABELS montecarlo TIMEOUT 172800
                     ENVIRONMENT "GF_DATA_DIR=${CMAKE_SOURCE_DIR}")

# ROS 1 bag export/import round trip (#12; only with GF_BUILD_ROS): rosbag info + Python rosbag
# readback, and bag replay == dataset replay (label `scenario`, ~25 s).
if(TARGET gf_ros)
  add_test(NAME scenario.rosbag_roundtrip
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/rosbag_roundtrip.sh $<TARGET_FILE:groundfusion>
                   ${CMAKE_SOURCE_DIR}/scenarios/office3.yaml ${CMAKE_BINARY_DIR}/runs/rosbag_roundtrip)
  set_tests_properties(scenario.rosbag_roundtrip PROPERTIES LABELS scenario TIMEOUT 600
                       ENVIRONMENT "GF_DATA_DIR=${CMAKE_SOURCE_DIR}")
endif()
