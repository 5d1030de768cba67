#pragma once
// The contact / slip mode schedule of the NMPC horizon (paper Sec. V-B): per stage and per
// wheel ground / object / swing, and for the TRBO-1D model per stage stick / slip with the
// slide direction d in {+1, -1}. The flags are inputs (a pre-defined schedule), as in the paper.
#include <array>
#include <cstdint>
#include <vector>

#include "pedi/model/contact_mode.hpp"

namespace pedi {

/// Object-ground contact during stage k (TRBO-1D only; ignored by the TRB NMPC).
enum class ObjectMode : std::uint8_t {
  Stick,  ///< sdot_o(t_k+1) = 0 and |f_o| <= mu_o N
  Slip    ///< d sdot_o(t_k+1) >= 0 and f_o = -d mu_o N
};

/// The modes of stage k (the interval [t_k, t_k+1]). Per wheel (ContactMode): Ground rolls with
/// vdot_c = 0 and mu_wheel_ground; Object rolls on the object's top with vdot_c = a_o (TRBO; 0 in
/// the TRB model) and mu_wheel_object; Swing has lambda = 0 and the contact point above the
/// clearance.
struct StageMode {
  std::array<ContactMode, 2> wheel{ContactMode::Ground,
                                   ContactMode::Ground};  ///< [0] left, [1] right
  ObjectMode object = ObjectMode::Stick;
  int slide_direction = 1;  ///< d: +1 or -1 (along the slide axis e_o); used when slipping
};

/// One StageMode per input stage k = 0..N-1. The terminal state x_N continues stage N-1's mode.
struct ContactSchedule {
  std::vector<StageMode> stages;

  ContactSchedule() = default;
  explicit ContactSchedule(int N, const StageMode& m = StageMode{}) : stages(N, m) {}
  int size() const { return static_cast<int>(stages.size()); }
  StageMode& operator[](int k) { return stages[k]; }
  const StageMode& operator[](int k) const { return stages[k]; }

  /// Both wheels rolling on the ground for N stages.
  static ContactSchedule ground(int N) { return ContactSchedule(N); }
  /// Shifts the schedule one stage forward in place (stage k takes k+1's mode, the last one is
  /// repeated). Does not allocate.
  void shift() {
    for (int k = 0; k + 1 < size(); ++k) stages[k] = stages[k + 1];
  }
};

}  // namespace pedi
