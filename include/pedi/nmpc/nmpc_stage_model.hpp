#pragma once
// The NMPC's stage model (paper eqs. 16-23): the generated TRB / TRBO-1D semi-implicit Euler
// step and, per stage, the constraints that the contact / slip schedule selects. See
// docs/nmpc.md for the list of rows per mode. Everything is sized at construction; set the
// schedule with setSchedule() (no allocation) before a solve.
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <vector>

#include "pedi/generated/param_layout.hpp"
#include "pedi/model/trb_params.hpp"
#include "pedi/nmpc/contact_schedule.hpp"
#include "pedi/nmpc/nmpc_config.hpp"
#include "pedi/ocp/stage_model.hpp"

namespace pedi {

class NmpcStageModel final : public ocp::StageModel {
 public:
  NmpcStageModel(const TrbParams& params, const NmpcConfig& config);

  /// Copies the schedule (size N, already validated by Nmpc). Does not allocate.
  void setSchedule(const ContactSchedule& schedule);
  const StageMode& mode(int k) const { return mode_[k]; }
  int horizon() const { return N_; }
  bool isTrbo() const { return trbo_; }
  /// Generated parameter array of stage k (the OnObject flags follow the schedule).
  const double* paramArray(int k) const { return p_[k].data(); }

  /// Row kinds (for tests and docs): which constraint a row of stage k is.
  enum class Row : unsigned char {
    RollingContact,   ///< vdot_c component = 0 (eq. 18-19)
    SwingForce,       ///< lambda component = 0
    TouchdownVel,     ///< v_c component (relative to the object) = 0 at touchdown
    TouchdownHeight,  ///< p_c,z = surface height at touchdown
    ObjectStick,      ///< sdot_o(t_k+1) = 0
    ObjectSlip,       ///< f_o + d mu_o N = 0
    FrictionFace,     ///< +-l_x or +-l_y - mu l_z <= 0 in the contact frame
    NormalMax,        ///< l_z - lambda_max <= 0
    Clearance,        ///< h_min - p_c,z <= 0
    CoulombStick,     ///< +-f_o - mu_o N <= 0
    SlipDirection     ///< -d sdot_o(t_k+1) <= 0
  };
  Row equalityRow(int k, int i) const { return eqRow_[k][i].kind; }
  Row inequalityRow(int k, int i) const { return inRow_[k][i].kind; }

  // StageModel
  bool dynamics(int k, const ocp::ConstVecRef& x, const ocp::ConstVecRef& u, ocp::VecRef x_next,
                ocp::MatRef A, ocp::MatRef B, bool jac) override;
  int maxEqualities(int k) const override;
  int numEqualities(int k) const override { return nEq_[k]; }
  bool equalities(int k, const ocp::ConstVecRef& x, const ocp::ConstVecRef& u, ocp::VecRef c,
                  ocp::MatRef Cx, ocp::MatRef Cu, bool jac) override;
  int maxInequalities(int k) const override;
  int numInequalities(int k) const override { return nIn_[k]; }
  bool inequalities(int k, const ocp::ConstVecRef& x, const ocp::ConstVecRef& u, ocp::VecRef g,
                    ocp::MatRef Gx, ocp::MatRef Gu, bool jac) override;
  /// Exact curvature from the generated weighted Hessians (qdd through the semi-implicit step,
  /// contact acceleration, contact forces in the contact frame, contact kinematics).
  bool hasConstraintHessian() const override { return true; }
  /// Scratch buffers exist per solver thread (currentStageWorker()).
  int maxConcurrentStages() const override { return kMaxWorkers; }
  bool constraintHessian(int k, const ocp::ConstVecRef& x, const ocp::ConstVecRef& u,
                         const ocp::ConstVecRef& lam_next, const ocp::ConstVecRef& mu,
                         const ocp::ConstVecRef& z, ocp::MatRef Hxx, ocp::MatRef Hxu,
                         ocp::MatRef Huu) override;
  void constraintHessianSparsity(int k, Eigen::Ref<ocp::BoolMatrix> Hxx,
                                 Eigen::Ref<ocp::BoolMatrix> Hxu,
                                 Eigen::Ref<ocp::BoolMatrix> Huu) const override;
  void constraintSparsity(int k, Eigen::Ref<ocp::BoolMatrix> Cx, Eigen::Ref<ocp::BoolMatrix> Cu,
                          Eigen::Ref<ocp::BoolMatrix> Gx,
                          Eigen::Ref<ocp::BoolMatrix> Gu) const override;
  void dynamicsSparsity(int k, Eigen::Ref<ocp::BoolMatrix> A,
                        Eigen::Ref<ocp::BoolMatrix> B) const override;

 private:
  struct RowSpec {
    Row kind = Row::RollingContact;
    int wheel = 0;       ///< wheel index (contact rows)
    int comp = 0;        ///< component / face index
    double value = 0.0;  ///< mu, bound, height or direction, as the kind needs
  };
  using Pattern = Eigen::Matrix<bool, Eigen::Dynamic, Eigen::Dynamic>;

  void buildRows(int k);
  /// Wheel contact kinematics (and their x-Jacobian when `jac`) into kin_ / kin_x_.
  void evalContactKinematics(const double* x, const double* p, bool jac);
  double mu(ContactMode m) const;
  void rowSparsity(const RowSpec& r, Eigen::Ref<ocp::BoolMatrix> Px, Eigen::Ref<ocp::BoolMatrix> Pu,
                   int row, bool has_u) const;

  TrbParams params_;
  NmpcConfig cfg_;
  bool trbo_;
  int N_, nx_, nu_, nq_;
  int velOff_;                                                ///< offset of qdot in x
  std::vector<std::array<double, generated::kNumParams>> p_;  ///< per stage 0..N
  std::vector<StageMode> mode_;                               ///< 0..N (N repeats N-1)
  std::vector<int> nEq_, nIn_;
  std::vector<std::array<RowSpec, 16>> eqRow_, inRow_;
  Eigen::Vector3d e_o_;
  // Scratch of one worker thread (col-major generated outputs, curvature weights and
  // non-zeros): one per solver thread, so that stages can be evaluated concurrently.
  struct Scratch {
    Eigen::MatrixXd A, B;
    Eigen::VectorXd acc, fl, kin;
    Eigen::MatrixXd acc_x, acc_u, fl_x, fl_u, kin_x;
    Eigen::VectorXd wq, wacc, wfl, wkin;
    std::vector<double> hnz;
  };
  static constexpr int kMaxWorkers = 2;
  std::vector<Scratch> scratch_;
  Scratch& scratch() { return scratch_[std::min(ocp::currentStageWorker(), kMaxWorkers - 1)]; }
  // structural patterns of the generated functions
  Pattern qddPx_, qddPu_, accPx_, accPu_, flPx_, flPu_, kinPx_;
  // the columns of each contact_force_local output's Jacobian row that can be non-zero: the
  // friction-pyramid rows are assembled over these (strided writes into the column-major G)
  std::array<std::vector<int>, 6> flColsX_, flColsU_;
  /// Where a generated weighted Hessian's lower-triangle non-zeros go in the blocks Hxx, Hxu,
  /// Huu (z = [x; u]), split once at construction so that adding them is branch-free: entries
  /// on a diagonal, below it (added at (r, c) and mirrored to (c, r)), and of the x-u block.
  struct HessianScatter {
    struct Entry {
      int t, r, c;  // non-zero index; row and column within the block
    };
    std::vector<Entry> xx_diag, xx_off, xu, uu_diag, uu_off;
    HessianScatter() = default;
    HessianScatter(int nnz, const int* rows, const int* cols, int nx);
    void add(const double* nz, ocp::MatRef& Hxx, ocp::MatRef& Hxu, ocp::MatRef& Huu) const;
  };
  HessianScatter qddHess_, accHess_, flHess_, kinHess_;
  /// The generated functions whose outputs the curved constraint rows are linear in.
  enum class CurvedOutput : unsigned char { ContactAcc, ContactForceLocal, ContactKinematics };
  template <class F>
  void forEachCurvedTerm(int k, F&& f) const;
  /// Output weights of stage k's rows (the rows are linear in these generated outputs).
  void outputWeights(int k, const ocp::ConstVecRef& mu, const ocp::ConstVecRef& z, bool& acc,
                     bool& fl, bool& kin);
};

}  // namespace pedi
