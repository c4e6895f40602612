find_package(GTest REQUIRED)
include(GoogleTest)

add_library(tv_test_fixtures STATIC Fixtures/TestFixtures.cpp Fixtures/ImageBaseline.cpp Fixtures/SampleStudyCache.cpp)
target_include_directories(tv_test_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tv_test_fixtures PUBLIC tv_logic GTest::gtest GTest::gtest_main)

# The sanitized build generates the sample study once (the test below, with the sanitized
# tumorvis) and the suites that start from it copy that one (Fixtures/TestFixtures.h,
# copyCachedSampleStudy) instead of generating it in each of their ~60 test processes.
if(TUMORVIS_SANITIZE)
  set(TV_SAMPLE_STUDY_CACHE ${CMAKE_BINARY_DIR}/sample-study-once)
  set(TV_SAMPLE_STUDY_PROPERTIES FIXTURES_REQUIRED tv_sample_study ENVIRONMENT TUMORVIS_TEST_SAMPLE_STUDY=${TV_SAMPLE_STUDY_CACHE})
endif()

# Tests are Release builds with assertions on. SAMPLE_STUDY: the binary's tests start from the
# sample study.
function(tv_add_test name)
  cmake_parse_arguments(ARG "SAMPLE_STUDY" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE tv_test_fixtures ${ARG_LIBS})
  target_compile_options(${name} PRIVATE -UNDEBUG)
  target_compile_definitions(${name} PRIVATE TUMORVIS_CH2_PATH="${TUMORVIS_CH2_PATH}"
    TUMORVIS_CH2BET_PATH="${TUMORVIS_CH2BET_PATH}")
  set(properties TIMEOUT 600)
  if(ARG_SAMPLE_STUDY)
    list(APPEND properties ${TV_SAMPLE_STUDY_PROPERTIES})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

tv_add_test(tv_core_tests SOURCES Unit/Core/CoreTest.cpp Unit/Core/OutputFilesTest.cpp Unit/Core/GeometryHelpersTest.cpp)
tv_add_test(tv_io_tests SOURCES Unit/IO/DicomLoadingTest.cpp Unit/IO/BadInputTest.cpp Unit/IO/NiftiTest.cpp
  Unit/IO/PetSuvTest.cpp Unit/IO/StudyImportTest.cpp Unit/IO/SegmentationTest.cpp Unit/IO/RtStructTest.cpp
  Unit/IO/CorruptInputTest.cpp Unit/IO/Int16LoadingTest.cpp)
tv_add_test(tv_sampledata_tests SAMPLE_STUDY SOURCES Unit/SampleData/SampleStudyTest.cpp Unit/SampleData/DicomConformanceTest.cpp
  LIBS tv_sampledata)
tv_add_test(tv_tumor_tests SAMPLE_STUDY SOURCES Unit/Tumor/TumorIndexTest.cpp Unit/Tumor/EllipsoidTest.cpp
  Unit/Tumor/SkeletonChangeTest.cpp LIBS tv_sampledata)
tv_add_test(tv_registration_tests SAMPLE_STUDY SOURCES Unit/Registration/RigidRegistrationTest.cpp LIBS tv_sampledata)
tv_add_test(tv_rendering_tests SOURCES Unit/Rendering/RenderingTest.cpp Unit/Rendering/EmptySpaceTest.cpp Unit/Rendering/ScreenSpaceTest.cpp
  Unit/Rendering/EffectGraphTest.cpp Unit/Rendering/RegressionTest.cpp Unit/Rendering/SphericalHarmonicsTest.cpp
  Unit/Rendering/IlluminationTest.cpp Unit/Rendering/SlicingTest.cpp Unit/Rendering/NormalShadingTest.cpp
  Unit/Rendering/AmbientOcclusionTest.cpp Unit/Rendering/AutoModelTest.cpp Unit/Rendering/ModelDescriptorTest.cpp
  Unit/Rendering/RayMarchTest.cpp
  Unit/Rendering/ReferenceTest.cpp Unit/Rendering/AmbientOcclusionTruthTest.cpp Unit/Rendering/GridLookupTruthTest.cpp
  Unit/Rendering/AccuracyPlotTest.cpp
  Unit/Rendering/SkippingEquivalenceTest.cpp)
target_compile_definitions(tv_rendering_tests PRIVATE TUMORVIS_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/Baselines")
tv_add_test(tv_shmaterials_tests SOURCES Unit/ShMaterials/LightProbeTest.cpp Unit/ShMaterials/MaterialTest.cpp
  Unit/ShMaterials/ShMaterialsModelTest.cpp Unit/ShMaterials/ShMaterialsReferenceTest.cpp)
tv_add_test(tv_comparison_tests SAMPLE_STUDY SOURCES Unit/Comparison/ComparisonTest.cpp Unit/Comparison/OverlapTableTest.cpp
  Unit/Comparison/EllipsoidDiagramTest.cpp Unit/Comparison/ChangeCloseupTest.cpp Unit/Slicing/PatientSlicerTest.cpp Unit/Slicing/SliceDisplayTest.cpp
  Unit/Comparison/ContextViewTest.cpp Unit/Comparison/LinkedStateTest.cpp LIBS tv_comparison tv_sampledata)
find_package(Qt5 5.15 REQUIRED COMPONENTS Test)
tv_add_test(tv_widget_tests SAMPLE_STUDY SOURCES Widgets/OffscreenQtMain.cpp Widgets/WidgetTest.cpp Widgets/BenchTableTest.cpp Widgets/StudyBrowserTest.cpp Widgets/OverlapTableTest.cpp Widgets/ChangeViewTest.cpp LIBS tv_TumorComparison_panel tv_IlluminationLab_panel tv_sampledata
  Qt5::Test)
target_compile_definitions(tv_widget_tests PRIVATE TUMORVIS_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/Baselines"
  TUMORVIS_WORKSTATION="$<TARGET_FILE:tumorvis-workstation>")
add_dependencies(tv_widget_tests tumorvis-workstation TumorComparison IlluminationLab)
# The 2D views' and the transfer-function editor's interaction (offscreen Qt).
tv_add_test(tv_view_tests SOURCES Widgets/OffscreenQtMain.cpp Widgets/SliceViewTest.cpp Widgets/TransferFunctionEditorTest.cpp Widgets/RenderSchedulerTest.cpp
  LIBS tv_TumorComparison_panel Qt5::Test)
tv_add_test(tv_cli_tests SAMPLE_STUDY SOURCES Cli/CliTest.cpp Cli/CliOutputSafetyTest.cpp Cli/CliStudyImportTest.cpp Cli/CliSegTest.cpp
  Cli/CliSliceTest.cpp Cli/CliBadInputTest.cpp Cli/CliCompareTest.cpp Cli/CliCompareChangeTest.cpp Cli/CliHelpTest.cpp Cli/CliUsageTest.cpp
  Cli/CliProbeTest.cpp)
target_compile_definitions(tv_cli_tests PRIVATE TUMORVIS_EXECUTABLE="$<TARGET_FILE:tumorvis>" TUMORVIS_README="${CMAKE_SOURCE_DIR}/README.md")
add_dependencies(tv_cli_tests tumorvis)

if(TUMORVIS_SANITIZE)
  add_test(NAME SampleStudy_generated_once
    COMMAND sh -c "rm -rf \"$1\" && \"$2\" sample-data \"$1\"" sh ${TV_SAMPLE_STUDY_CACHE} $<TARGET_FILE:tumorvis>)
  set_tests_properties(SampleStudy_generated_once PROPERTIES FIXTURES_SETUP tv_sample_study TIMEOUT 600)
endif()

add_test(NAME Installed_tree_finds_its_presets_without_the_checkout
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/Cli/installed_tree_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(Installed_tree_finds_its_presets_without_the_checkout PROPERTIES TIMEOUT 300)

# PACS against a real Orthanc that the test starts on free loopback ports and stops by pid
# (also when it fails: PR_SET_PDEATHSIG). One CTest entry: the tests share one Orthanc and run in order.
add_executable(tv_pacs_tests Pacs/PacsCliTest.cpp Pacs/OrthancServer.cpp)
target_link_libraries(tv_pacs_tests PRIVATE tv_test_fixtures)
target_compile_options(tv_pacs_tests PRIVATE -UNDEBUG)
target_compile_definitions(tv_pacs_tests PRIVATE TUMORVIS_EXECUTABLE="$<TARGET_FILE:tumorvis>")
add_dependencies(tv_pacs_tests tumorvis)
add_test(NAME PacsCli_against_Orthanc COMMAND tv_pacs_tests)
set_tests_properties(PacsCli_against_Orthanc PROPERTIES TIMEOUT 300 LABELS pacs)
add_executable(tv_pacs_dialog_tests Pacs/PacsDialogTest.cpp Pacs/OrthancServer.cpp)
target_link_libraries(tv_pacs_dialog_tests PRIVATE tv_test_fixtures tv_widgets Qt5::Test)
target_include_directories(tv_pacs_dialog_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(tv_pacs_dialog_tests PRIVATE -UNDEBUG)
add_test(NAME PacsQueryDialog_against_Orthanc COMMAND env -u DISPLAY $<TARGET_FILE:tv_pacs_dialog_tests>)
set_tests_properties(PacsQueryDialog_against_Orthanc PROPERTIES TIMEOUT 120 LABELS pacs)

# tv_logic links no VTK (checked at configure time on its link libraries): a binary of tv_logic
# alone, the IO tests, loads no VTK library.
add_test(NAME Logic_alone_loads_no_VTK_library
  COMMAND sh -c "readelf -d \"$1\" | grep NEEDED | grep -q libvtk && echo \"$1 needs VTK\" && exit 1; exit 0" sh $<TARGET_FILE:tv_io_tests>)
# CI fails if a Logic file includes Qt (also checked at build time by tv_check_logic_qt_free).
add_test(NAME Logic_includes_no_Qt_header
  COMMAND ${CMAKE_COMMAND} -DLOGIC_DIR=${CMAKE_SOURCE_DIR}/Logic -P ${CMAKE_SOURCE_DIR}/cmake/CheckLogicQtFree.cmake)

if(TUMORVIS_BUILD_PYTHON)
  add_subdirectory(Python)
endif()

if(TUMORVIS_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif()
