# The application's use cases as a library (ingest a video, plan and merge, find a stored plan, cook a dish, a kitchen for a dish), under the command
# line, the tests and the benchmarks.
foonkb_layer(foonkb_pipeline PUBLIC foonkb_task foonkb_motion foonkb_llm foonkb_store foonkb_graph foonkb_model
  PRIVATE foonkb_exporters foonkb_video foonkb_perception)
