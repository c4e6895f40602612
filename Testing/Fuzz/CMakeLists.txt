# libFuzzer targets (TUMORVIS_FUZZ=ON, clang): the DICOM series loader, the NIfTI reader, the
# DICOM SEG and RTSTRUCT readers and the JSON parsers, each over a seed corpus generated from
# small synthetic images, Debian's pydicom test files and the sample study. CTest runs each
# target for a bounded number of executions on its seeds, and over every input that once
# crashed (regressions/TARGET/).
set(TV_FUZZ_RUNS 3000 CACHE STRING "Executions per fuzz target in the CTest run")

# The readers the targets reach, on their own: they build (and the targets can run) before the
# rest of Logic. The same flags as tv_logic's objects, so ccache serves the second copy.
set(logic ${CMAKE_SOURCE_DIR}/Logic)
file(GLOB fuzz_io_sources ${logic}/Core/*.cpp ${logic}/IO/*.cpp)
add_library(tv_fuzz_io STATIC ${fuzz_io_sources} ${logic}/Tumor/TumorIndex.cpp ${logic}/Tumor/OverlapStatistics.cpp
  ${logic}/Rendering/TransferFunction.cpp
  # The TF's "materials" are checked as the sh-materials model projects them.
  ${logic}/Rendering/Illumination/ShMaterials/Material.cpp ${logic}/Rendering/SphericalHarmonics/SphericalHarmonics.cpp)
target_include_directories(tv_fuzz_io PUBLIC ${logic})
target_include_directories(tv_fuzz_io SYSTEM PUBLIC ${ITK_INCLUDE_DIRS})
# As Logic/CMakeLists.txt links tv_logic.
target_link_libraries(tv_fuzz_io PUBLIC ${ITK_LIBRARIES} DCMTK::dcmdata DCMTK::dcmseg DCMTK::dcmfg DCMTK::dcmiod DCMTK::dcmrt
  DCMTK::dcmjpeg DCMTK::dcmjpls DCMTK::oflog DCMTK::ofstd glm::glm TBB::tbb nlohmann_json::nlohmann_json ZLIB::ZLIB ITKniftiio)
target_compile_definitions(tv_fuzz_io PUBLIC TUMORVIS_RESOURCES_DIR="${CMAKE_SOURCE_DIR}/Resources"
  PRIVATE TUMORVIS_SOURCE_RESOURCES_DIR="${CMAKE_SOURCE_DIR}/Resources") # Core/Resources.cpp

set(pydicom_files /usr/lib/python3/dist-packages/pydicom/data/test_files)
set(pydicom_seeds "")
if(EXISTS ${pydicom_files})
  set(pydicom_seeds ${pydicom_files})
endif()

# Synthetic seeds (readers and writers only) and the sample study's files (the whole of Logic
# and SampleData); both through the sanitizers, like everything in this tree.
add_executable(tv_fuzz_seeds FuzzSeeds.cpp)
target_link_libraries(tv_fuzz_seeds PRIVATE tv_fuzz_io)
set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds)
add_custom_command(OUTPUT ${seeds}/stamp
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${seeds}
  COMMAND $<TARGET_FILE:tv_fuzz_seeds> ${seeds} ${pydicom_seeds}
  COMMAND ${CMAKE_COMMAND} -E touch ${seeds}/stamp
  DEPENDS tv_fuzz_seeds
  COMMENT "Generating the synthetic fuzz seed corpus")
set(sample_seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds-sample)
set(corpus_stamps ${seeds}/stamp)
# The sample study's seeds need the whole of Logic and SampleData built with the fuzz flags; the
# test suite's short run (scripts/test.sh) does without them and builds only the readers.
option(TUMORVIS_FUZZ_SAMPLE_SEEDS "Seed the fuzz targets with the sample study's files too" ON)
if(TUMORVIS_FUZZ_SAMPLE_SEEDS)
  add_executable(tv_fuzz_sample_seeds FuzzSampleSeeds.cpp)
  # The generator's own files reach more of ITK's neighborhood iterators (see the list).
  target_compile_options(tv_sampledata PRIVATE -fsanitize-ignorelist=${CMAKE_SOURCE_DIR}/cmake/ubsan-itk-sampledata-ignorelist.txt)
  target_link_libraries(tv_fuzz_sample_seeds PRIVATE tv_logic tv_sampledata)
  add_custom_command(OUTPUT ${sample_seeds}/stamp
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${sample_seeds}
    COMMAND $<TARGET_FILE:tv_fuzz_sample_seeds> ${sample_seeds} ${TUMORVIS_CH2_PATH}
    COMMAND ${CMAKE_COMMAND} -E touch ${sample_seeds}/stamp
    DEPENDS tv_fuzz_sample_seeds
    COMMENT "Generating the sample study's fuzz seeds")
  list(APPEND corpus_stamps ${sample_seeds}/stamp)
endif()
add_custom_target(tv_fuzz_corpus ALL DEPENDS ${corpus_stamps})

foreach(target Dicom Nifti Json Seg RtStruct)
  string(TOLOWER ${target} kind)
  add_executable(tv_fuzz_${kind} Fuzz${target}.cpp)
  target_link_libraries(tv_fuzz_${kind} PRIVATE tv_fuzz_io)
  target_link_options(tv_fuzz_${kind} PRIVATE -fsanitize=fuzzer,address,undefined)
  set(corpora ${seeds}/${kind})
  if(TUMORVIS_FUZZ_SAMPLE_SEEDS AND kind MATCHES "^(dicom|json|seg)$")
    list(APPEND corpora ${sample_seeds}/${kind})
  endif()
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
