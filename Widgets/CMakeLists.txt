# tv_widgets: Qt5 widgets that show Logic results and edit a module's linked state.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent)
set(CMAKE_AUTOMOC ON)
add_library(tv_widgets STATIC
  ComparisonStateModel.cpp
  EllipsoidDiagramView.cpp
  ImageConversion.cpp
  RenderView.cpp
  RingDiagramWidget.cpp
  SliceView.cpp
  StudyBrowserDialog.cpp
  TransferFunctionEditor.cpp
)
target_include_directories(tv_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tv_widgets PUBLIC tv_logic Qt5::Widgets Qt5::Concurrent
  VTK::RenderingOpenGL2 VTK::RenderingCore VTK::FiltersSources VTK::FiltersGeneral VTK::CommonTransforms)
vtk_module_autoinit(TARGETS tv_widgets MODULES VTK::RenderingOpenGL2)
