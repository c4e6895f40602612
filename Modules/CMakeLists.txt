add_subdirectory(Cli)
add_subdirectory(Host)

# A module: its panel as a static library (widget tests link it directly) and the Qt plugin
# that creates it, built into <build>/plugins and installed into lib/tumorvis/plugins.
function(tv_add_module name)
  cmake_parse_arguments(ARG "" "PLUGIN" "PANEL" ${ARGN})
  find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent)
  set(panel tv_${name}_panel)
  add_library(${panel} STATIC ${ARG_PANEL})
  set_target_properties(${panel} PROPERTIES AUTOMOC ON)
  target_include_directories(${panel} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${panel} PUBLIC tv_widgets tv_module_widget Qt5::Concurrent)
  add_library(${name} MODULE ${ARG_PLUGIN})
  set_target_properties(${name} PROPERTIES AUTOMOC ON PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins
    BUILD_RPATH "${CMAKE_BINARY_DIR}/lib" INSTALL_RPATH "$ORIGIN/../..")
  target_link_libraries(${name} PRIVATE ${panel})
  install(TARGETS ${name} LIBRARY DESTINATION lib/tumorvis/plugins)
  add_dependencies(tumorvis-workstation ${name})
endfunction()

add_subdirectory(TumorComparison)
add_subdirectory(IlluminationLab)
