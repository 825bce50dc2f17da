// Motion planning speed: collision checks per second (one arm state against the kitchen scene),
// inverse-kinematics calls per second (the closed form alone, and with limits and seed ordering),
// planning time per step (p50/p95), success rate and failed steps by cause (no IK, collision, time
// limit) over plans x 20 seeds, and the floor: the same RRT-Connect transfer queries through OMPL
// with a validity checker that always says yes.
// Usage: motion_bench [--env FILE] [--seeds N] [--arena FILE.db] [PLAN ...]
//   defaults (relative to the source tree, where it runs): data/environments/dual_ur3e.json, 20 seeds,
//   tests/support/motion_gyudon_plan.txt.
//   --arena writes the planning runs in OMPL's benchmark database format (the SQLite schema that
//   ompl_benchmark_statistics.py writes and Planner Arena opens; the file is replaced): one experiment
//   per plan, the step planner and the always-valid floor as two planner configurations, one run per
//   step and seed (time, solved, status, path_length, step, seed).
// A step counts as feasible when its poses have inverse-kinematics solutions (a plan that hands an
// object to an arm that cannot reach it is infeasible there, not a planner failure).
// Rates are per CPU second of the benchmark's thread; planning times are wall-clock, as the planner
// reports them (so they grow when the machine is shared). One line per figure.
#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <unistd.h>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "bench/measure.h"
#include "planner/motion/motion_planner.h"
#include "planner/task/plan.h"
#include "src/model/error.h"
#include "src/store/sqlite.h"

using namespace foonkb;
using namespace foonkb::motion;
using foonkb::bench::percentile;

namespace {

JointVector random_joints(const ArmModel& arm, std::mt19937_64& random) {
  JointVector joints;
  for (int j = 0; j < kArmJoints; ++j) joints[j] = std::uniform_real_distribution<double>(arm.lower[j], arm.upper[j])(random);
  return joints;
}

// CPU time of this thread: rates that do not depend on what else the machine runs.
double thread_cpu_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) / 1e9;
}

// Runs `call` in batches until at least a CPU second has passed; calls per CPU second.
template <typename Call>
double rate(Call&& call) {
  const double start = thread_cpu_seconds();
  long calls = 0;
  while (thread_cpu_seconds() - start < 1.0)
    for (int i = 0; i < 1000; ++i, ++calls) call(calls);
  return static_cast<double>(calls) / (thread_cpu_seconds() - start);
}

// Why a step has no motion, as the planner reports it; also the Planner Arena "status" enum.
enum class StepOutcome { Solved, NoInverse, InCollision, OutOfTime, Other };
constexpr std::array<const char*, 5> kOutcomeNames{"solved", "no IK solution", "in collision",
                                                   "no path within the time limit", "other failure"};

StepOutcome outcome_of(const StepMotion& step) {
  if (step.solved) return StepOutcome::Solved;
  if (step.failure.rfind("no IK solution", 0) == 0) return StepOutcome::NoInverse;
  if (step.contact) return StepOutcome::InCollision;
  if (step.failure.find("within the") != std::string::npos) return StepOutcome::OutOfTime;
  return StepOutcome::Other;
}

// One planner query for the benchmark database.
struct ArenaRun {
  int planner = 0;  // 0: the step planner, 1: the floor (RRT-Connect, every state valid)
  double seconds = 0, path_length = 0;
  StepOutcome outcome = StepOutcome::Solved;
  int step = 0, seed = 0;
};

struct ArenaExperiment {
  std::string name;
  double total_seconds = 0;
  std::vector<ArenaRun> runs;
};

// Writes the experiments in the schema of OMPL's ompl_benchmark_statistics.py, in one transaction.
void write_arena(const std::filesystem::path& file, const std::vector<ArenaExperiment>& experiments,
                 const StepPlannerSettings& settings, int seeds) {
  std::filesystem::remove(file);
  sqlite::Database database = sqlite::Database::open(file);
  database.execute(R"(
    CREATE TABLE experiments (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512), totaltime REAL,
      timelimit REAL, memorylimit REAL, runcount INTEGER, version VARCHAR(128), hostname VARCHAR(1024),
      cpuinfo TEXT, date DATETIME, seed INTEGER, setup TEXT);
    CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512) NOT NULL, settings TEXT);
    CREATE TABLE enums (name VARCHAR(512), value INTEGER, description TEXT, PRIMARY KEY (name, value));
    CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
      time REAL, solved BOOLEAN, status ENUM, path_length REAL, step INTEGER, seed INTEGER,
      FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
      FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
    CREATE TABLE progress (runid INTEGER, time REAL, PRIMARY KEY (runid, time),
      FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE);
    BEGIN;)", "create the benchmark database");
  sqlite::Statement add_enum(database, "INSERT INTO enums (name, value, description) VALUES ('status', ?, ?)", "enum");
  for (std::size_t value = 0; value < kOutcomeNames.size(); ++value)
    add_enum.start().bind(1, static_cast<int64_t>(value)).bind(2, kOutcomeNames[value]).run();
  sqlite::Statement add_planner(database, "INSERT INTO plannerConfigs (name, settings) VALUES (?, ?)", "planner");
  const std::string planner_settings = "{\"time_limit\": " + std::to_string(settings.transfer.time_limit_seconds) +
                                       ", \"max_goal_configurations\": " + std::to_string(settings.max_goal_configurations) + "}";
  add_planner.start().bind(1, "geometric_StepPlanner_RRTConnect").bind(2, planner_settings).run();
  add_planner.start().bind(1, "geometric_RRTConnect_always_valid").bind(2, planner_settings).run();
  char host[256] = "";
  gethostname(host, sizeof host - 1);
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::gmtime(&now));
  sqlite::Statement add_experiment(database,
                                   "INSERT INTO experiments (name, totaltime, timelimit, memorylimit, runcount, version, "
                                   "hostname, cpuinfo, date, seed, setup) VALUES (?, ?, ?, 0, ?, 'foonkb motion_bench', ?, '', ?, 1, ?)",
                                   "experiment");
  sqlite::Statement add_run(database,
                            "INSERT INTO runs (experimentid, plannerid, time, solved, status, path_length, step, seed) "
                            "VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                            "run");
  for (const ArenaExperiment& experiment : experiments) {
    add_experiment.start()
        .bind(1, experiment.name)
        .bind(2, std::optional<double>(experiment.total_seconds))
        .bind(3, std::optional<double>(settings.transfer.time_limit_seconds))
        .bind(4, static_cast<int64_t>(experiment.runs.size()))
        .bind(5, std::string_view(host))
        .bind(6, std::string_view(date))
        .bind(7, "every step of the plan, seeds 1.." + std::to_string(seeds))
        .run();
    const int64_t experiment_id = database.last_insert_id();
    for (const ArenaRun& run : experiment.runs)
      add_run.start()
          .bind(1, experiment_id)
          .bind(2, static_cast<int64_t>(run.planner + 1))
          .bind(3, std::optional<double>(run.seconds))
          .bind(4, static_cast<int64_t>(run.outcome == StepOutcome::Solved))
          .bind(5, static_cast<int64_t>(run.outcome))
          .bind(6, std::optional<double>(run.path_length))
          .bind(7, static_cast<int64_t>(run.step))
          .bind(8, static_cast<int64_t>(run.seed))
          .run();
  }
  database.execute("COMMIT", "commit the benchmark database");
}

}  // namespace

int main(int argc, char** argv) try {
  std::string environment_file = "data/environments/dual_ur3e.json";
  int seeds = 20;
  std::vector<std::string> plan_files;
  std::string arena_file;
  CLI::App app("Motion planning speed: collision checks, IK calls, planning time per step, success rate, OMPL floor");
  app.add_option("--env", environment_file, "environment file")->check(CLI::ExistingFile);
  app.add_option("--seeds", seeds, "seeds per plan")->check(CLI::PositiveNumber);
  app.add_option("--arena", arena_file, "write the runs in OMPL's benchmark database format (Planner Arena)");
  app.add_option("plans", plan_files, "plan files (JSON or text) to motion-plan")->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  if (plan_files.empty()) plan_files.push_back("tests/support/motion_gyudon_plan.txt");

  auto library = task::MotionLibrary::load(task::default_motion_library_path());
  auto environment = task::Environment::load(environment_file, library);
  RobotModel robot = load_robot_model(default_robot_model_path());
  std::printf("environment: %s\n", environment_file.c_str());

  // Collision checks: random in-limit states of the left arm against the whole kitchen.
  {
    KitchenLayout kitchen = KitchenLayout::from_environment(environment, robot);
    CollisionScene scene(robot);
    kitchen.fill_scene(scene, robot);
    std::mt19937_64 random(1);
    std::vector<JointVector> states;
    for (int i = 0; i < 4096; ++i) states.push_back(random_joints(robot.arms[0], random));
    long colliding = 0, checked = 0;
    double per_second = rate([&](long call) {
      colliding += scene.collision(0, states[call % states.size()]) ? 1 : 0;
      ++checked;
    });
    std::printf("collision checks: %.0f /CPU s (one arm state against the scene; %.0f%% of random states collide)\n",
                per_second, 100.0 * colliding / checked);
  }

  // Inverse kinematics of reachable poses (forward kinematics of random states).
  {
    Arm arm(robot.arms[0]);
    ArmKinematics kinematics(robot.arms[0].dh);
    std::mt19937_64 random(2);
    std::vector<Eigen::Isometry3d> flanges, tools;
    for (int i = 0; i < 4096; ++i) {
      JointVector joints = random_joints(robot.arms[0], random);
      flanges.push_back(kinematics.forward(joints));
      tools.push_back(arm.tool_pose(joints));
    }
    long solutions = 0;
    double closed_form = rate([&](long call) { solutions += kinematics.inverse(flanges[call % flanges.size()]).count; });
    std::printf("IK calls (closed form, up to 8 solutions): %.0f /CPU s\n", closed_form);
    double ordered = rate([&](long call) {
      solutions += static_cast<long>(arm.inverse(tools[call % tools.size()], robot.arms[0].home).size());
    });
    std::printf("IK calls (world TCP pose, joint limits, ordered by seed): %.0f /CPU s\n", ordered);
  }

  // Planning: every plan with seeds 1..N.
  std::vector<double> step_ms, transfer_floor_ms;
  long steps_attempted = 0, steps_solved = 0, steps_infeasible = 0, plans_solved = 0, runs = 0, planned_steps = 0;
  double planning_cpu_seconds = 0;
  std::vector<ArenaExperiment> experiments;
  for (const std::string& plan_file : plan_files) {
    task::Plan plan = task::read_plan(plan_file, library);
    long plan_solved_runs = 0;
    std::array<long, kOutcomeNames.size()> outcomes{};
    std::vector<double> plan_ms;
    ArenaExperiment& experiment = experiments.emplace_back();
    experiment.name = std::filesystem::path(plan_file).stem().string() + " in " + std::filesystem::path(environment_file).stem().string();
    for (int seed = 1; seed <= seeds; ++seed) {
      StepPlannerSettings settings;
      settings.transfer.seed = static_cast<std::uint32_t>(seed);
      MotionPlanner planner(robot, library, environment, settings);
      const double cpu_before = thread_cpu_seconds();
      PlanMotions motions = planner.plan(plan);
      planning_cpu_seconds += thread_cpu_seconds() - cpu_before;
      planned_steps += static_cast<long>(motions.steps.size());
      ++runs;
      if (motions.solved()) ++plans_solved, ++plan_solved_runs;
      for (const StepMotion& step : motions.steps) {
        ++steps_attempted;
        const StepOutcome outcome = outcome_of(step);
        ++outcomes[static_cast<std::size_t>(outcome)];
        experiment.runs.push_back({0, step.planning_seconds, step.path_length(), outcome, step.step + 1, seed});
        experiment.total_seconds += step.planning_seconds;
        if (outcome == StepOutcome::Solved) {
          ++steps_solved;
          step_ms.push_back(step.planning_seconds * 1000);
          plan_ms.push_back(step.planning_seconds * 1000);
        } else if (outcome == StepOutcome::NoInverse) {
          ++steps_infeasible;
        }
      }
      // The floor: each transfer of the solved steps again, every state valid.
      if (seed != 1) continue;
      CollisionScene empty(robot);
      TransferSettings floor;
      floor.check_collisions = false;
      floor.direct_first = false;  // RRT-Connect itself, not the straight-motion shortcut
      for (const StepMotion& step : motions.steps)
        for (const MotionPhase& phase : step.phases) {
          if (phase.straight_line || phase.path.size() < 2) continue;
          for (int repeat = 1; repeat <= seeds; ++repeat) {
            floor.seed = static_cast<std::uint32_t>(repeat);
            TransferResult result = TransferPlanner(empty, step.arm, floor).plan(phase.path.front(), {phase.path.back()});
            const bool solved = result.status == TransferStatus::Solved;
            if (solved) transfer_floor_ms.push_back(result.seconds * 1000);
            double length = 0;
            for (std::size_t i = 1; i < result.path.size(); ++i) length += (result.path[i] - result.path[i - 1]).norm();
            experiment.runs.push_back({1, result.seconds, length, solved ? StepOutcome::Solved : StepOutcome::OutOfTime,
                                       step.step + 1, repeat});
          }
        }
    }
    std::printf("plan %s: %zu steps, %ld/%d seeds with every step planned, step p50 %.1f ms, p95 %.1f ms\n",
                plan_file.c_str(), plan.steps.size(), plan_solved_runs, seeds, percentile(plan_ms, 0.5),
                percentile(plan_ms, 0.95));
    std::printf("  failed steps over %d seeds:", seeds);
    for (std::size_t outcome = 1; outcome < outcomes.size(); ++outcome)
      std::printf("%s %ld %s", outcome == 1 ? "" : ",", outcomes[outcome], kOutcomeNames[outcome]);
    std::printf("\n");
  }
  const long feasible = steps_attempted - steps_infeasible;
  std::printf("planning time per step: p50 %.1f ms, p95 %.1f ms, max %.1f ms over %zu solved steps\n",
              percentile(step_ms, 0.5), percentile(step_ms, 0.95), percentile(step_ms, 1.0), step_ms.size());
  std::printf("planning CPU time per step: mean %.1f ms (%ld steps)\n",
              planned_steps > 0 ? 1000 * planning_cpu_seconds / static_cast<double>(planned_steps) : 0.0, planned_steps);
  std::printf("success rate: %.1f%% of feasible steps (%ld/%ld), %ld infeasible (no IK), %ld/%ld runs with every step\n",
              feasible > 0 ? 100.0 * steps_solved / feasible : 0.0, steps_solved, feasible, steps_infeasible, plans_solved, runs);
  std::printf("floor (OMPL RRT-Connect, validity always yes, same transfer queries): p50 %.3f ms, p95 %.3f ms over %zu queries\n",
              percentile(transfer_floor_ms, 0.5), percentile(transfer_floor_ms, 0.95), transfer_floor_ms.size());
  if (!arena_file.empty()) {
    write_arena(arena_file, experiments, StepPlannerSettings{}, seeds);
    std::printf("wrote %s (OMPL benchmark database)\n", arena_file.c_str());
  }
  return 0;
} catch (const Error& error) {
  std::fprintf(stderr, "motion_bench: %s\n", error.what());
  return 2;
}
