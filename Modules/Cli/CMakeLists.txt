add_executable(tumorvis
  main.cpp
  Arguments.cpp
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
target_link_libraries(tumorvis PRIVATE tv_comparison tv_logic tv_sampledata)
target_compile_definitions(tumorvis PRIVATE TUMORVIS_VERSION="${PROJECT_VERSION}")
install(TARGETS tumorvis RUNTIME DESTINATION bin)
