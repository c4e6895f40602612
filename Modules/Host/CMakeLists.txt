# tumorvis-workstation: the Qt host; plugins are found in <build>/plugins.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent)
set(CMAKE_AUTOMOC ON)
add_library(tv_module_interface INTERFACE)
target_include_directories(tv_module_interface INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tv_module_interface INTERFACE Qt5::Widgets)
# ModuleWidget has signals: its moc output lives in one small library shared by host and plugins.
add_library(tv_module_widget SHARED ModuleInterface.h ModuleWidget.cpp)
target_link_libraries(tv_module_widget PUBLIC tv_module_interface)
set_target_properties(tv_module_widget PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

add_executable(tumorvis-workstation main.cpp MainWindow.cpp)
target_link_libraries(tumorvis-workstation PRIVATE tv_module_widget tv_sampledata tv_widgets tv_logic Qt5::Widgets Qt5::Concurrent)
target_compile_definitions(tumorvis-workstation PRIVATE TUMORVIS_VERSION="${PROJECT_VERSION}"
  TUMORVIS_CH2_PATH="${TUMORVIS_CH2_PATH}")
set_target_properties(tumorvis-workstation PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
  BUILD_RPATH "${CMAKE_BINARY_DIR}/lib")
# Installed: bin/tumorvis-workstation, lib/libtv_module_widget.so, lib/tumorvis/plugins/*.so
# (the host looks in <exe>/../lib/tumorvis/plugins).
set_target_properties(tumorvis-workstation PROPERTIES INSTALL_RPATH "$ORIGIN/../lib")
install(TARGETS tumorvis-workstation RUNTIME DESTINATION bin)
install(TARGETS tv_module_widget LIBRARY DESTINATION lib)
