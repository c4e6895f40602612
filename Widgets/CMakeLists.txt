# tv_widgets: Qt5 widgets that show Logic results and edit a module's linked state.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent)
set(CMAKE_AUTOMOC ON)
add_library(tv_widgets STATIC
  ChangeView.cpp
  ComparisonStateModel.cpp
  EllipsoidDiagramView.cpp
  ImageConversion.cpp
  OverlapLegendWidget.cpp
  OverlapTableWidget.cpp
  PacsQueryDialog.cpp
  RenderView.cpp
  RingDiagramWidget.cpp
  SliceView.cpp
  StudyBrowserDialog.cpp
  TransferFunctionEditor.cpp
)
target_include_directories(tv_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# No VTK rendering here: every view (the ellipsoid diagram too) is Logic's CPU renderer, so
# the workstation needs no OpenGL and runs under QT_QPA_PLATFORM=offscreen.
target_link_libraries(tv_widgets PUBLIC tv_comparison tv_logic Qt5::Widgets Qt5::Concurrent)
