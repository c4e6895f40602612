# libFuzzer targets (TUMORVIS_FUZZ=ON, clang): the DICOM series loader, the NIfTI reader and
# the JSON parsers, each over a seed corpus generated from the sample study, Debian's pydicom
# test files and small images of every encoding. CTest runs each target for a bounded number
# of executions on its seeds, and over every input that once crashed (regressions/TARGET/).
set(TV_FUZZ_RUNS 3000 CACHE STRING "Executions per fuzz target in the CTest run")

add_executable(tv_fuzz_seeds FuzzSeeds.cpp)
target_link_libraries(tv_fuzz_seeds PRIVATE tv_logic tv_sampledata)
target_link_options(tv_fuzz_seeds PRIVATE -fsanitize=address,undefined)

set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_custom_command(OUTPUT ${seeds}/stamp
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${seeds}
  COMMAND $<TARGET_FILE:tv_fuzz_seeds> ${seeds} ${TUMORVIS_CH2_PATH}
  COMMAND ${CMAKE_COMMAND} -E touch ${seeds}/stamp
  DEPENDS tv_fuzz_seeds
  COMMENT "Generating the fuzz seed corpus")
add_custom_target(tv_fuzz_corpus ALL DEPENDS ${seeds}/stamp)

set(pydicom_files /usr/lib/python3/dist-packages/pydicom/data/test_files)
foreach(target Dicom Nifti Json)
  string(TOLOWER ${target} kind)
  add_executable(tv_fuzz_${kind} Fuzz${target}.cpp)
  target_link_libraries(tv_fuzz_${kind} PRIVATE tv_logic)
  target_link_options(tv_fuzz_${kind} PRIVATE -fsanitize=fuzzer,address,undefined)
  set(corpora ${seeds}/${kind})
  if(kind STREQUAL "dicom" AND EXISTS ${pydicom_files})
    list(APPEND corpora ${pydicom_files})
  endif()
  set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${kind})
  file(MAKE_DIRECTORY ${work})
  # New inputs go to the work folder (first), the seeds stay as generated.
  add_test(NAME Fuzz_${target}_bounded_run
    COMMAND tv_fuzz_${kind} -runs=${TV_FUZZ_RUNS} -max_len=262144 -timeout=30 -rss_limit_mb=3072 ${work} ${corpora})
  set_tests_properties(Fuzz_${target}_bounded_run PROPERTIES TIMEOUT 900)
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${kind})
  if(EXISTS ${regressions})
    add_test(NAME Fuzz_${target}_regressions COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:tv_fuzz_${kind}>
      -DFOLDER=${regressions} -P ${CMAKE_CURRENT_SOURCE_DIR}/RunRegressions.cmake)
  endif()
endforeach()
