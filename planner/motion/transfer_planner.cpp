#include "planner/motion/transfer_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

namespace foonkb::motion {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

// OMPL's uniform sampler with its own seed instead of one drawn from the process-wide generator.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& information, std::uint32_t seed) : og::RRTConnect(information) {
    rng_.setLocalSeed(seed);
    setNearestNeighbors<ompl::NearestNeighborsLinear>();
  }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& information, std::uint32_t seed) : og::PathSimplifier(information) {
    rng_.setLocalSeed(seed);
  }
};

void to_state(const JointVector& joints, ob::State* state) {
  auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  for (int i = 0; i < kArmJoints; ++i) values[i] = joints[i];
}

JointVector from_state(const ob::State* state) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  JointVector joints;
  for (int i = 0; i < kArmJoints; ++i) joints[i] = values[i];
  return joints;
}

}  // namespace

TransferPlanner::TransferPlanner(CollisionScene& scene, int arm, TransferSettings settings)
    : scene_(scene), arm_(arm), settings_(settings) {}

TransferResult TransferPlanner::plan(const JointVector& start, const std::vector<JointVector>& goals) {
  auto began = std::chrono::steady_clock::now();
  TransferResult result;
  auto finish = [&](TransferResult& done) -> TransferResult {
    done.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    scene_.set_joints(arm_, start);
    return done;
  };
  const std::string& hand = scene_.arm(arm_).model().hand;

  if (settings_.check_collisions) {
    if (auto contact = scene_.collision(arm_, start)) {
      result.status = TransferStatus::StartInCollision;
      result.contact = contact;
      result.failure = "start in collision: " + contact->describe() + " touch";
      return finish(result);
    }
  }
  std::vector<JointVector> free_goals;
  std::vector<int> goal_index;
  for (std::size_t i = 0; i < goals.size(); ++i) {
    std::optional<Contact> contact;
    if (settings_.check_collisions) contact = scene_.collision(arm_, goals[i]);
    if (!contact) {
      free_goals.push_back(goals[i]);
      goal_index.push_back(static_cast<int>(i));
    } else if (!result.contact) {
      result.contact = contact;
    }
  }
  if (free_goals.empty()) {
    result.status = TransferStatus::GoalInCollision;
    result.failure = goals.empty() ? "no goal configuration for " + hand
                                   : "goal in collision: " + result.contact->describe() + " touch in every " +
                                         std::to_string(goals.size()) + " inverse-kinematics solution(s)";
    return finish(result);
  }
  result.contact.reset();

  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  auto space = std::make_shared<ob::RealVectorStateSpace>(kArmJoints);
  ob::RealVectorBounds bounds(kArmJoints);
  const ArmModel& model = scene_.arm(arm_).model();
  for (int i = 0; i < kArmJoints; ++i) {
    bounds.setLow(i, model.lower[i]);
    bounds.setHigh(i, model.upper[i]);
  }
  space->setBounds(bounds);
  const std::uint32_t seed = settings_.seed == 0 ? 1 : settings_.seed;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* owner) { return std::make_shared<SeededSampler>(owner, seed); });

  auto information = std::make_shared<ob::SpaceInformation>(space);
  CollisionScene& scene = scene_;
  const int arm = arm_;
  const bool check = settings_.check_collisions;
  information->setStateValidityChecker([&scene, arm, check](const ob::State* state) {
    return !check || !scene.collision(arm, from_state(state));
  });
  // The resolution is a fraction of the space's extent; this makes it collision_resolution radians.
  information->setStateValidityCheckingResolution(settings_.collision_resolution / space->getMaximumExtent());
  information->setup();

  ob::ScopedState<> start_state(space);
  to_state(start, start_state.get());
  if (settings_.direct_first) {
    // Nearest goal first: a free straight joint-space motion is what RRT-Connect and the
    // simplifier would end with anyway, found without growing trees.
    std::vector<std::size_t> order(free_goals.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return (free_goals[a] - start).norm() < (free_goals[b] - start).norm();
    });
    ob::ScopedState<> goal_state(space);
    for (std::size_t i : order) {
      to_state(free_goals[i], goal_state.get());
      if (!information->checkMotion(start_state.get(), goal_state.get())) continue;
      result.path = {start, goals[goal_index[i]]};
      result.goal = goal_index[i];
      result.status = TransferStatus::Solved;
      return finish(result);
    }
  }

  auto problem = std::make_shared<ob::ProblemDefinition>(information);
  problem->addStartState(start_state);
  auto goal = std::make_shared<ob::GoalStates>(information);
  for (const JointVector& joints : free_goals) {
    ob::ScopedState<> state(space);
    to_state(joints, state.get());
    goal->addState(state);
  }
  problem->setGoal(goal);

  auto planner = std::make_shared<SeededRRTConnect>(information, seed);
  if (settings_.range > 0) planner->setRange(settings_.range);
  planner->setProblemDefinition(problem);
  planner->setup();
  ob::IterationTerminationCondition iterations(settings_.max_iterations);
  ob::PlannerStatus status = planner->solve(
      ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(settings_.time_limit_seconds), iterations));

  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    result.status = TransferStatus::NoPath;
    double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    result.failure = "no path for " + hand + " within the " +
                     (elapsed >= settings_.time_limit_seconds ? "time limit of " + std::to_string(settings_.time_limit_seconds) + " s"
                                                                : "budget of " + std::to_string(settings_.max_iterations) + " iterations");
    return finish(result);
  }
  auto path = std::static_pointer_cast<og::PathGeometric>(problem->getSolutionPath());
  if (settings_.check_collisions) {
    SeededSimplifier simplifier(information, seed);
    simplifier.reduceVertices(*path);
    simplifier.shortcutPath(*path);
    simplifier.reduceVertices(*path);
  }
  for (std::size_t i = 0; i < path->getStateCount(); ++i) result.path.push_back(from_state(path->getState(i)));
  // The simplifier may end on any goal state; report which one.
  double best = INFINITY;
  for (std::size_t i = 0; i < free_goals.size(); ++i) {
    double distance = (free_goals[i] - result.path.back()).norm();
    if (distance < best) {
      best = distance;
      result.goal = goal_index[i];
    }
  }
  result.path.back() = goals[result.goal];
  result.status = TransferStatus::Solved;
  return finish(result);
}

}  // namespace foonkb::motion
