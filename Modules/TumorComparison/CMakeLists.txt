# The TumorComparison module plugin, built into <build>/plugins.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent)
set(CMAKE_AUTOMOC ON)
# The panel is a static library too, so widget tests drive it without loading the plugin.
add_library(tv_tumor_comparison_panel STATIC TumorComparisonPanel.cpp)
target_include_directories(tv_tumor_comparison_panel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tv_tumor_comparison_panel PUBLIC tv_widgets tv_module_widget Qt5::Concurrent)
add_library(TumorComparison MODULE TumorComparisonPlugin.cpp)
target_link_libraries(TumorComparison PRIVATE tv_tumor_comparison_panel)
set_target_properties(TumorComparison PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins PREFIX ""
  BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
add_dependencies(tumorvis-workstation TumorComparison)
set_target_properties(TumorComparison PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
install(TARGETS TumorComparison LIBRARY DESTINATION lib/tumorvis/plugins)
