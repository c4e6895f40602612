add_subdirectory(Cli)
add_subdirectory(Host)
add_subdirectory(TumorComparison)
add_subdirectory(IlluminationLab)
