find_package(benchmark REQUIRED)
add_executable(tv_ellipsoid_benchmark EllipsoidBenchmark.cpp)
target_link_libraries(tv_ellipsoid_benchmark PRIVATE tv_logic tv_sampledata benchmark::benchmark)
target_compile_definitions(tv_ellipsoid_benchmark PRIVATE TUMORVIS_CH2_PATH="${TUMORVIS_CH2_PATH}")

# The peer benchmark needs VTK's rendering (run under Xvfb); it is not part of the tests.
if(TARGET VTK::RenderingVolumeOpenGL2)
  add_executable(tv_vtk_peer_benchmark VtkPeerBenchmark.cpp)
  target_link_libraries(tv_vtk_peer_benchmark PRIVATE tv_logic VTK::RenderingVolume VTK::RenderingVolumeOpenGL2
    VTK::RenderingOpenGL2 VTK::RenderingCore)
  target_compile_definitions(tv_vtk_peer_benchmark PRIVATE TUMORVIS_CH2_PATH="${TUMORVIS_CH2_PATH}")
  vtk_module_autoinit(TARGETS tv_vtk_peer_benchmark MODULES VTK::RenderingVolumeOpenGL2 VTK::RenderingOpenGL2)
endif()

add_executable(tv_change_benchmark ChangeBenchmark.cpp)
target_link_libraries(tv_change_benchmark PRIVATE tv_comparison tv_sampledata benchmark::benchmark)
target_compile_definitions(tv_change_benchmark PRIVATE TUMORVIS_CH2_PATH="${TUMORVIS_CH2_PATH}")

add_executable(tv_raycast_benchmark RayCastBenchmark.cpp)
target_link_libraries(tv_raycast_benchmark PRIVATE tv_logic benchmark::benchmark)
target_compile_definitions(tv_raycast_benchmark PRIVATE TUMORVIS_CH2_PATH="${TUMORVIS_CH2_PATH}")

add_executable(tv_slice_benchmark SliceBenchmark.cpp)
target_link_libraries(tv_slice_benchmark PRIVATE tv_comparison benchmark::benchmark)
target_compile_definitions(tv_slice_benchmark PRIVATE TUMORVIS_CH2_PATH="${TUMORVIS_CH2_PATH}" TUMORVIS_CH2BET_PATH="${TUMORVIS_CH2BET_PATH}")
add_executable(tv_context_view_benchmark ContextViewBenchmark.cpp)
target_link_libraries(tv_context_view_benchmark PRIVATE tv_comparison tv_logic benchmark::benchmark)
target_compile_definitions(tv_context_view_benchmark PRIVATE TUMORVIS_CH2_PATH="${TUMORVIS_CH2_PATH}" TUMORVIS_CH2BET_PATH="${TUMORVIS_CH2BET_PATH}")

add_executable(tv_slice_model_benchmark SliceModelBenchmark.cpp)
target_link_libraries(tv_slice_model_benchmark PRIVATE tv_logic benchmark::benchmark)
target_compile_definitions(tv_slice_model_benchmark PRIVATE TUMORVIS_CH2_PATH="${TUMORVIS_CH2_PATH}")

# Table 5.1 of the thesis on this machine and the sh-materials gallery (a plain program: its
# rows are minutes of projection, not Google Benchmark iterations).
add_executable(tv_truth_table TruthTable.cpp)
target_link_libraries(tv_truth_table PRIVATE tv_logic)
target_compile_definitions(tv_truth_table PRIVATE TUMORVIS_CH2_PATH="${TUMORVIS_CH2_PATH}")
add_executable(tv_shmaterials_table ShMaterialsTable.cpp)
target_link_libraries(tv_shmaterials_table PRIVATE tv_logic)
target_compile_definitions(tv_shmaterials_table PRIVATE TUMORVIS_CH2_PATH="${TUMORVIS_CH2_PATH}")
