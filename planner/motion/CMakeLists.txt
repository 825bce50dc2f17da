find_package(Eigen3 REQUIRED)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)  # lower-case; gives OMPL_INCLUDE_DIRS and OMPL_LIBRARIES, no target
# The headers expose Eigen and the task layer's plans; FCL and OMPL stay inside.
foonkb_layer(foonkb_motion PUBLIC foonkb_task Eigen3::Eigen PRIVATE foonkb_model fcl ${OMPL_LIBRARIES})
# Public: a user seeds OMPL's random numbers itself (ompl/util/RandomNumbers.h).
target_include_directories(foonkb_motion SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
# The robot model a command uses when none is given (see robot_model.h).
target_compile_definitions(foonkb_motion PRIVATE FOONKB_ROBOT_MODEL_DEFAULT="${PROJECT_SOURCE_DIR}/data/robot/dual_ur3e.json")
