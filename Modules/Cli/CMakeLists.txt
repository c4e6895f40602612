# The command line is declared with CLI11 (Debian's libcli11-dev, header-only).
find_package(CLI11 2.1 REQUIRED CONFIG)

# One command, three executables: `tumorvis` (FrontEnd.cpp, the C++ runtime only) execs
# tumorvis-light (LightMain.cpp: info, convert, --version) or tumorvis-full (main.cpp: every
# command). The light one is linked with --as-needed so it loads only the loaders' shared
# libraries (no VTK, no HDF5 and its curl/TLS chain): `ldd build/Modules/Cli/tumorvis-light`.
add_library(tv_cli_base OBJECT
  Arguments.cpp
  CommandLine.cpp
  CommandTable.cpp
  OptionDeclarations.cpp
  TerminalProgress.cpp
  CommandInfo.cpp
  CommandConvert.cpp
)
target_link_libraries(tv_cli_base PUBLIC tv_logic CLI11::CLI11)
target_compile_definitions(tv_cli_base PRIVATE TUMORVIS_VERSION="${PROJECT_VERSION}")

add_executable(tumorvis-full
  main.cpp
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
target_link_libraries(tumorvis-full PRIVATE tv_cli_base tv_comparison tv_logic tv_sampledata CLI11::CLI11)

add_executable(tumorvis-light LightMain.cpp)
target_link_libraries(tumorvis-light PRIVATE tv_cli_base tv_logic CLI11::CLI11)
target_link_options(tumorvis-light PRIVATE -Wl,--as-needed)

add_executable(tumorvis FrontEnd.cpp)
# Building (or testing) `tumorvis` builds the executables it execs.
add_dependencies(tumorvis tumorvis-light tumorvis-full)

install(TARGETS tumorvis RUNTIME DESTINATION bin)
install(TARGETS tumorvis-light tumorvis-full RUNTIME DESTINATION libexec)
