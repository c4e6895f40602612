# The command line is declared with CLI11 (Debian's libcli11-dev, header-only).
find_package(CLI11 2.1 REQUIRED CONFIG)

add_executable(tumorvis
  main.cpp
  Arguments.cpp
  CommandTable.cpp
  OptionDeclarations.cpp
  TerminalProgress.cpp
  CommandInfo.cpp
  CommandConvert.cpp
  CommandSampleData.cpp
  CommandRegister.cpp
  CommandBench.cpp
  CommandIndex.cpp
  CommandStats.cpp
  CommandEllipsoids.cpp
  CommandRender.cpp
  CommandChange.cpp
  CommandCompare.cpp
  CommandSlice.cpp
  CommandStudy.cpp
  CommandSeg.cpp
  CommandPacs.cpp
  PacsOptions.cpp
)
target_link_libraries(tumorvis PRIVATE tv_comparison tv_logic tv_sampledata CLI11::CLI11)
target_compile_definitions(tumorvis PRIVATE TUMORVIS_VERSION="${PROJECT_VERSION}")
install(TARGETS tumorvis RUNTIME DESTINATION bin)
