# The IlluminationLab module plugin, built into <build>/plugins.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent)
set(CMAKE_AUTOMOC ON)
add_library(tv_illumination_lab_panel STATIC IlluminationLabPanel.cpp)
target_include_directories(tv_illumination_lab_panel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tv_illumination_lab_panel PUBLIC tv_widgets tv_module_widget Qt5::Concurrent)
add_library(IlluminationLab MODULE IlluminationLabPlugin.cpp)
target_link_libraries(IlluminationLab PRIVATE tv_illumination_lab_panel)
set_target_properties(IlluminationLab PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins PREFIX ""
  BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
add_dependencies(tumorvis-workstation IlluminationLab)
set_target_properties(IlluminationLab PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
install(TARGETS IlluminationLab LIBRARY DESTINATION lib/tumorvis/plugins)
