find_package(Eigen3 REQUIRED)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)  # lower-case; gives OMPL_INCLUDE_DIRS and OMPL_LIBRARIES, no target
foonkb_layer(foonkb_motion LINK foonkb_core Eigen3::Eigen fcl ${OMPL_LIBRARIES})
if(TARGET foonkb_motion)
  target_include_directories(foonkb_motion SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
endif()
