# The application's use cases as a library (ingest a video, plan and merge), under the command
# line, the tests and the benchmarks.
foonkb_layer(foonkb_pipeline LINK foonkb_core foonkb_exporters foonkb_video foonkb_task foonkb_llm foonkb_perception)
