// One NMPC solve from the Tron1 stance with a velocity command, and the plan it returns: what a
// user checks first when the NMPC is new to them (did it solve, how fast, what does the plan
// ask the ground for?).
//
//   nmpc_plan [--out DIR] [--speed M_PER_S] [--yaw-rate RAD_PER_S] [--threads 1|2]
//
// Default command: 0.5 m/s forward and 0.5 rad/s yaw, both wheels on the ground over the whole
// horizon (N = 25 stages of 0.02 s). Prints the solver status, iterations and solve time, then
// the planned contact forces per stage (on each wheel, world frame) with the torso's planned
// speed and yaw rate. Writes DIR/nmpc_plan.csv and, if matplotlib is available,
// DIR/nmpc_plan.png.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/plot_csv.hpp"
#include "pedi/model/trb_index.hpp"
#include "pedi/nmpc/nmpc.hpp"

namespace {

using namespace pedi;

int run(int argc, char** argv) {
  std::string out_dir = "out/nmpc_plan";
  double speed_mps = 0.5, yaw_rate_radps = 0.5;
  int threads = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      out_dir = argv[++i];
    } else if (a == "--speed" && i + 1 < argc) {
      speed_mps = std::atof(argv[++i]);
    } else if (a == "--yaw-rate" && i + 1 < argc) {
      yaw_rate_radps = std::atof(argv[++i]);
    } else if (a == "--threads" && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: nmpc_plan [--out DIR] [--speed M_PER_S] [--yaw-rate RAD_PER_S] "
                   "[--threads 1|2]\n");
      return 2;
    }
  }
  std::filesystem::create_directories(out_dir);

  NmpcConfig cfg;  // Tron1 defaults: TRB model, N = 25, dt = 0.02 s, Riccati IPM
  cfg.riccati.num_threads = threads;
  Nmpc nmpc(TrbParams::tron1(), cfg);
  const int N = nmpc.horizon(), nq = nmpc.nx() / 2;
  const double dt = cfg.dt;

  const Eigen::VectorXd x0 = nmpc.stanceState();  // standing still, balanced
  NmpcReference ref = nmpc.makeReference();
  if (!nmpc.fillVelocityReference(x0, speed_mps, yaw_rate_radps, ref)) {
    std::fprintf(stderr, "nmpc_plan: the reference has the wrong sizes\n");
    return 1;
  }
  const ContactSchedule schedule = ContactSchedule::ground(N);
  std::printf(
      "NMPC (TRB, N = %d, dt = %.3f s, %d thread%s): from the stance, command %.2f m/s "
      "forward, %.2f rad/s yaw\n",
      N, dt, threads, threads == 1 ? "" : "s", speed_mps, yaw_rate_radps);

  const NmpcSolution& sol = nmpc.solve(x0, ref, schedule);
  std::printf("status %s (%s), %d iterations, solve time %.2f ms (cold start), objective %.4g\n",
              toString(sol.status), sol.message, sol.stats.iterations, 1e3 * sol.stats.solve_time_s,
              sol.stats.objective);
  std::printf("KKT residuals: primal %.1e, dual %.1e, complementarity %.1e\n",
              sol.stats.primal_residual, sol.stats.dual_residual, sol.stats.complementarity);

  std::ofstream csv(out_dir + "/nmpc_plan.csv");
  csv << "t,lambda_L_x,lambda_L_y,lambda_L_z,lambda_R_x,lambda_R_y,lambda_R_z,torso_vx,"
         "torso_vy,torso_z,yaw,yaw_rate,tau_L,tau_R\n";
  std::printf("\nplanned contact forces on the wheels (world frame, N) and torso motion:\n");
  std::printf("%5s %6s | %8s %8s %8s | %8s %8s %8s | %7s %7s %7s\n", "stage", "t [s]", "L x", "L y",
              "L z", "R x", "R y", "R z", "v [m/s]", "yaw", "yaw'");
  for (int k = 0; k < N; ++k) {
    const Eigen::VectorXd& u = sol.u[k];
    const Eigen::VectorXd& x = sol.x[k + 1];  // the state the stage's input leads to
    const Eigen::Vector3d lam_L = u.segment<3>(trb::grf(0)), lam_R = u.segment<3>(trb::grf(1));
    const double vx = x[nq + trb::kTorsoPos], vy = x[nq + trb::kTorsoPos + 1];
    const double yaw = x[trb::kTorsoEuler + 2], yaw_rate = x[nq + trb::kTorsoEuler + 2];
    std::printf("%5d %6.2f | %8.2f %8.2f %8.2f | %8.2f %8.2f %8.2f | %7.3f %7.3f %7.3f\n", k,
                k * dt, lam_L.x(), lam_L.y(), lam_L.z(), lam_R.x(), lam_R.y(), lam_R.z(),
                std::hypot(vx, vy), yaw, yaw_rate);
    csv << k * dt << ',' << lam_L.x() << ',' << lam_L.y() << ',' << lam_L.z() << ',' << lam_R.x()
        << ',' << lam_R.y() << ',' << lam_R.z() << ',' << vx << ',' << vy << ','
        << x[trb::kTorsoPos + 2] << ',' << yaw << ',' << yaw_rate << ',' << u[trb::wheelTorque(0)]
        << ',' << u[trb::wheelTorque(1)] << '\n';
  }
  csv.close();
  const double weight = TrbParams::tron1().totalMass() * TrbParams::tron1().gravity_mps2;
  std::printf(
      "\n(the robot weighs %.1f N; the normal forces carry it, the tangential ones turn "
      "and speed it up)\n",
      weight);
  std::printf("CSV log: %s/nmpc_plan.csv\n", out_dir.c_str());
  examples::plotCsv(out_dir + "/nmpc_plan.csv", out_dir + "/nmpc_plan.png",
                    "lambda_L_x,lambda_R_x,lambda_L_y,lambda_R_y,lambda_L_z,lambda_R_z,torso_vx,"
                    "yaw_rate");
  return sol.ok() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "nmpc_plan: %s\n", e.what());
    return 1;
  }
}
