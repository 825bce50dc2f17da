find_package(Eigen3 REQUIRED)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)  # lower-case; gives OMPL_INCLUDE_DIRS and OMPL_LIBRARIES, no target
foonkb_layer(foonkb_motion LINK foonkb_core foonkb_task Eigen3::Eigen fcl ${OMPL_LIBRARIES})
if(TARGET foonkb_motion)
  target_include_directories(foonkb_motion SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
endif()
if(TARGET foonkb_motion)
  # The robot model a command uses when none is given (see robot_model.h).
  target_compile_definitions(foonkb_motion PRIVATE FOONKB_ROBOT_MODEL_DEFAULT="${PROJECT_SOURCE_DIR}/data/robot/dual_ur3e.json")
endif()
