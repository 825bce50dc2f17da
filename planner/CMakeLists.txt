add_subdirectory(task)        # motion library, environment, validator, offline search, plan formats
add_subdirectory(llm)         # OpenAI-compatible chat client, prompts, re-planning loop
add_subdirectory(perception)  # target object nodes from scenes (lexicon, or the LLM)
add_subdirectory(motion)      # UR3e kinematics, FCL scene, OMPL planning, trajectories
