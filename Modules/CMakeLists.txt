add_subdirectory(Cli)
