cmake_minimum_required(VERSION 3.22)
# VTK's CMake config needs the C language enabled.
project(Tumorvis VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TUMORVIS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TUMORVIS_BUILD_TESTS "Build the test suite" ON)
option(TUMORVIS_BUILD_BENCHMARKS "Build the benchmarks" ON)

# The Python module (python/): on when pybind11 and Python's headers are found. Debian's
# /usr/bin/python3 is preferred over another python3 on PATH (a pyenv one), since numpy,
# pytest and dask come from Debian's python3-* packages; -DPython3_EXECUTABLE=... overrides.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the tumorvis module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(pybind11_FOUND AND NOT TUMORVIS_SANITIZE)
  # (A sanitized extension cannot load into an unsanitized interpreter: off under TUMORVIS_SANITIZE.)
  option(TUMORVIS_BUILD_PYTHON "Build the tumorvis Python module (pybind11)" ON)
else()
  option(TUMORVIS_BUILD_PYTHON "Build the tumorvis Python module (pybind11)" OFF)
  if(NOT pybind11_FOUND)
    message(STATUS "Python module off: pybind11 or Python's headers not found (Debian: pybind11-dev python3-dev)")
  endif()
endif()

option(TUMORVIS_FUZZ "Build only Logic and the libFuzzer targets of Testing/Fuzz (clang)" OFF)

if(TUMORVIS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TUMORVIS_FUZZ needs clang: -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage instrumentation for libFuzzer in every Logic file; the targets link the fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # Debian's ITK 5.2 ships an itk_compiler_detection.h generated for GCC only ("#error
  # Unsupported compiler" under clang): clang passes as GCC 9 for ITK's (and GLM's) checks.
  add_compile_options(-U__clang__ -fgnuc-version=9 -Wno-builtin-macro-redefined)
  # One ITK 5.2 header's pointer arithmetic on a null buffer is excluded from UBSan (see the list).
  add_compile_options(-fsanitize-ignorelist=${CMAKE_SOURCE_DIR}/cmake/ubsan-itk-ignorelist.txt)
  add_link_options(-fsanitize=address,undefined)
endif()

if(TUMORVIS_SANITIZE)
  # Every UBSan check but pointer-overflow: ITK 5.2's neighbourhood iterators
  # (itkConstNeighborhoodIterator.hxx:705, itkConstShapedNeighborhoodIterator.hxx:82, inside
  # ConnectedComponentImageFilter) offset a null buffer pointer they never dereference, and gcc
  # has no ignore list to exclude just those headers (the clang fuzz build does exclude only them).
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=pointer-overflow -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

# Logic must stay Qt-free: the build fails (target tv_check_logic_qt_free is part of ALL)
# if any file under Logic/ includes a Qt header.
add_custom_target(tv_check_logic_qt_free ALL
  COMMAND ${CMAKE_COMMAND} -DLOGIC_DIR=${CMAKE_SOURCE_DIR}/Logic
          -P ${CMAKE_SOURCE_DIR}/cmake/CheckLogicQtFree.cmake
  COMMENT "Checking that Logic/ includes no Qt header")

find_package(ITK 5.2 REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIONIFTI ITKIOPNG ITKIOTransformBase
  ITKIOTransformInsightLegacy ITKImageGrid ITKImageFunction ITKTransform ITKConnectedComponents
  ITKSmoothing ITKImageFilterBase ITKIOTransformHDF5 ITKRegistrationMethodsv4 ITKOptimizersv4
  ITKMetricsv4 ITKSpatialObjects ITKLabelMap)
find_package(DCMTK REQUIRED CONFIG)
find_package(ZLIB REQUIRED)
# VTK: tv_comparison's change surface (ImagingGeneral, FiltersCore) and the peer benchmark's
# rendering; tv_logic links none of it. One find_package for all: Debian's VTK config resolves
# its X11 and GLEW dependencies only for the components of the first call.
find_package(VTK 9.1 REQUIRED COMPONENTS ImagingGeneral FiltersCore CommonDataModel CommonCore
  RenderingVolume RenderingVolumeOpenGL2 RenderingOpenGL2 RenderingCore FiltersSources FiltersGeneral
  CommonTransforms)
find_package(glm REQUIRED CONFIG)
find_package(TBB REQUIRED CONFIG)
find_package(nlohmann_json 3 REQUIRED CONFIG)
# qhull (reentrant) has no CMake config in Debian 12's libqhull-dev: found by path.
find_path(QHULL_INCLUDE_DIR libqhull_r/qhull_ra.h REQUIRED)
find_library(QHULL_R_LIBRARY qhull_r REQUIRED)

set(TUMORVIS_CH2_PATH "/usr/share/mricron/templates/ch2.nii.gz" CACHE FILEPATH
  "Colin27 T1 brain shipped by Debian's mricron-data (source of the sample study)")
set(TUMORVIS_CH2BET_PATH "/usr/share/mricron/templates/ch2bet.nii.gz" CACHE FILEPATH
  "Brain-extracted Colin27 (brain voxels for registration errors)")

add_subdirectory(Logic)
# Logic links no Qt (DESIGN.md): its include check runs at build time, this one on its link
# libraries. tv_logic links no VTK either: only tv_comparison does (Logic/CMakeLists.txt).
get_target_property(tv_logic_links tv_logic LINK_LIBRARIES)
foreach(library IN LISTS tv_logic_links)
  if(library MATCHES "Qt[0-9]*::|[Qq]t5")
    message(FATAL_ERROR "tv_logic links ${library}: Logic must not depend on Qt")
  endif()
  if(library MATCHES "^VTK::|vtk")
    message(FATAL_ERROR "tv_logic links ${library}: only tv_comparison may link VTK (the change surface)")
  endif()
endforeach()
add_subdirectory(SampleData)
install(DIRECTORY Resources/ DESTINATION share/tumorvis/Resources)
if(TUMORVIS_FUZZ)
  enable_testing()
  add_subdirectory(Testing/Fuzz)
  return()
endif()
add_subdirectory(Widgets)
add_subdirectory(Modules)
if(TUMORVIS_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "TUMORVIS_BUILD_PYTHON needs pybind11 (Debian: pybind11-dev python3-dev)")
  endif()
  add_subdirectory(python)
endif()

if(TUMORVIS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(Testing)
endif()
