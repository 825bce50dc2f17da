add_subdirectory(pipeline)  # the use cases: ingest a video, plan and merge
add_subdirectory(cli)       # the foonkb executable
