add_subdirectory(cli)  # the foonkb executable
