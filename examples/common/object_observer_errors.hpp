#pragma once
// Shared by the pedipulation examples on scene_desk.xml: the object observer in the loop, and
// its error against the simulated object along the slide axis, accumulated over a run and
// printed next to the task's result.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pedi/estimation/object_observer.hpp"
#include "pedi/model/trb_params.hpp"
#include "pedi/sim/closed_loop.hpp"

namespace pedi::examples {

/// The observer on scene_desk.xml's "object" along params.object_axis_W: alongside a truth-fed
/// run, or with `feed` the controllers on the estimator and the object stream on the observer.
/// The sensors get Tron1's noise (what the estimator and the observer read).
inline void observeDeskObject(const TrbParams& params, bool feed, sim::ClosedLoopConfig& loop_cfg,
                              sim::MujocoSimConfig& sim_cfg) {
  loop_cfg.object_state_body = "object";
  loop_cfg.object_observer.axis_W = params.object_axis_W;
  loop_cfg.object_observer.object_mass_kg = params.object_mass_kg;
  loop_cfg.object_observer.friction_object_ground = 0.3;  // the object/ground pair
  loop_cfg.run_object_observer = true;
  loop_cfg.use_estimator = loop_cfg.observe_object = feed;
  sim_cfg.noise = sim::SensorNoise::tron1();
}

struct ObjectObserverErrors {
  double sum_sq_position = 0.0, sum_sq_velocity = 0.0;
  double max_position_m = 0.0, max_velocity_mps = 0.0;
  double lost_track_s = 0.0;  ///< time with status LostTrack
  long samples = 0;

  /// One sample: the observer's output against the true position / velocity along the axis,
  /// `dt_s` the time the sample stands for.
  void add(const ObjectObserverOutput& o, double position_m, double velocity_mps, double dt_s) {
    const double e_p = o.position_m - position_m, e_v = o.velocity_mps - velocity_mps;
    sum_sq_position += e_p * e_p;
    sum_sq_velocity += e_v * e_v;
    max_position_m = std::max(max_position_m, std::abs(e_p));
    max_velocity_mps = std::max(max_velocity_mps, std::abs(e_v));
    if (o.status == ObjectObserverStatus::LostTrack) lost_track_s += dt_s;
    ++samples;
  }
  double rmsPosition() const { return std::sqrt(sum_sq_position / std::max(1L, samples)); }
  double rmsVelocity() const { return std::sqrt(sum_sq_velocity / std::max(1L, samples)); }

  /// One line: `mode` says how the observer ran, `last` is its final output.
  void print(const char* mode, const ObjectObserverOutput& last) const {
    std::printf(
        "object observer (%s): position error RMS %.4f m, max %.4f m; velocity error RMS "
        "%.4f m/s, max %.4f m/s; %.3f s in LostTrack (%ld losses), status at the end %s\n",
        mode, rmsPosition(), max_position_m, rmsVelocity(), max_velocity_mps, lost_track_s,
        last.lost_track_events, toString(last.status));
  }
};

}  // namespace pedi::examples
