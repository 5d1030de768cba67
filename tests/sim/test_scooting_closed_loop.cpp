// The scooting experiment in closed loop, CI-sized (two cycles each): the board must move more
// than 1 cm per cycle (the paper's feasibility criterion) without the robot falling, by the
// paper's mechanism (a forward force on the board above its static friction while braking, a
// lower normal force while braking than standing, sliding when the plan says slip and not
// otherwise); re-planning from a noisy board-pose stream must do the same; an infeasible board
// gets the planner's status and the robot keeps standing. Bounds set before the first run.
#include <gtest/gtest.h>

#include "pedi/sim/scooting_run.hpp"

namespace pedi {
namespace {

const rbd::RobotModel& robot() {
  static const rbd::RobotModel r = rbd::RobotModel::fromUrdfFile(sim::sceneFile("tron1.urdf"));
  return r;
}

void expectScoots(const sim::ScootingRunConfig& cfg, const sim::ScootingResult& r) {
  ASSERT_EQ(static_cast<int>(r.displacement_m.size()), cfg.cycles);
  for (int c = 0; c < cfg.cycles; ++c) EXPECT_GT(r.displacement_m[c], 0.01) << "cycle " << c + 1;
  EXPECT_FALSE(r.fell);
  EXPECT_EQ(r.controller.wbc_failures, 0);
  EXPECT_LT(r.controller.nmpc_failures, r.controller.nmpc_solves / 20);
  const double static_friction =
      cfg.cycle.limits.mu_object_ground * (r.lambda_z_static_N + cfg.board_mass_kg * 9.81);
  EXPECT_GT(r.brake_forward_force_peak_N, static_friction);
  EXPECT_LT(r.lambda_z_brake_mean_N, r.lambda_z_static_N);
  EXPECT_GT(r.board_sliding_fraction_in_slip, 0.5);
  EXPECT_LT(r.board_sliding_fraction_in_stick, 0.2);
}

TEST(ScootingClosedLoop, TwoCyclesMoveTheBoardMoreThanACentimetreEach) {
  sim::ScootingRunConfig cfg;
  cfg.cycles = 2;
  cfg.tail_s = 0.3;
  sim::ScootingRun run(robot(), cfg);
  ASSERT_TRUE(run.plan().ok()) << run.plan().message;
  const sim::ScootingResult& r = run.run();
  RecordProperty("displacement_m", std::to_string(r.total_displacement_m));
  expectScoots(cfg, r);
}

TEST(ScootingClosedLoop, ReplanningFromANoisyBoardStreamStillScoots) {
  sim::ScootingRunConfig cfg;
  cfg.cycles = 2;
  cfg.tail_s = 0.3;
  cfg.replan_each_cycle = true;
  cfg.object_position_noise_std_m = 1e-3;
  sim::ScootingRun run(robot(), cfg);
  ASSERT_TRUE(run.plan().ok()) << run.plan().message;
  const sim::ScootingResult& r = run.run();
  EXPECT_EQ(r.replans, 1);
  EXPECT_EQ(r.replan_failures, 0);
  expectScoots(cfg, r);
}

TEST(ScootingClosedLoop, InfeasibleBoardIsReportedAndTheRobotKeepsStanding) {
  sim::ScootingRunConfig cfg;
  cfg.cycles = 1;
  cfg.board_mass_kg = 500.0;
  cfg.tail_s = 1.0;
  sim::ScootingRun run(robot(), cfg);
  EXPECT_EQ(run.plan().status, PlannerStatus::Infeasible) << run.plan().message;
  const sim::ScootingResult& r = run.run();
  EXPECT_FALSE(r.fell);
  EXPECT_TRUE(r.displacement_m.empty());
  EXPECT_EQ(r.controller.wbc_failures, 0);
  EXPECT_LT(std::abs(run.sim().bodyState("object").velocity_W.x()), 0.01);
}

}  // namespace
}  // namespace pedi
