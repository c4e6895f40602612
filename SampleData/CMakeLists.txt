# tv_sampledata: the generator of the sample study (real T1 of Debian's mricron-data,
# synthetic T2/PET/masks with ground truth).
add_library(tv_sampledata STATIC
  SampleStudyDesign.cpp
  SampleStudyGenerator.cpp
  SampleTruth.cpp
  SyntheticContrast.cpp
  TumorShape.cpp
)
target_include_directories(tv_sampledata PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tv_sampledata PUBLIC tv_logic)
target_compile_definitions(tv_sampledata PUBLIC TUMORVIS_CH2_PATH="${TUMORVIS_CH2_PATH}"
  TUMORVIS_CH2BET_PATH="${TUMORVIS_CH2BET_PATH}")
