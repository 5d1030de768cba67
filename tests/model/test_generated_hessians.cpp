// Every generated weighted Hessian F_hess(inputs, p, w, H) = sum_i w_i d^2 F_i / dz^2 against
// central finite differences of the weighted gradient J(z)' w of its own exact Jacobian F_jac, at
// 100 random states, inputs and weights; plus exact symmetry, the lower-triangle sparsity
// pattern, F_hess_nz scattered over it, and the structurally zero uu block of every qdd.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "pedi/generated/frontal.hpp"
#include "pedi/generated/registry.hpp"
#include "pedi/generated/sagittal.hpp"
#include "pedi/generated/trb.hpp"
#include "pedi/generated/trbo1d.hpp"
#include "sampling.hpp"

namespace {

using namespace pedi::generated;

// The signatures the NMPC calls (inputs, p, w, H).
using HessXU = void (*)(const double*, const double*, const double*, const double*, double*);
using HessX = void (*)(const double*, const double*, const double*, double*);
static_assert(std::is_same_v<decltype(&trb_qdd_hess), HessXU>);
static_assert(std::is_same_v<decltype(&trb_qdd_hess_nz), HessXU>);
static_assert(std::is_same_v<decltype(&trbo1d_qdd_hess), HessXU>);
static_assert(std::is_same_v<decltype(&trb_contact_acc_hess), HessXU>);
static_assert(std::is_same_v<decltype(&trb_contact_force_local_hess), HessXU>);
static_assert(std::is_same_v<decltype(&trb_contact_kinematics_hess), HessX>);
static_assert(std::is_same_v<decltype(&trb_contact_kinematics_hess_nz), HessX>);
static_assert(std::is_same_v<decltype(&trbo1d_contact_acc_hess), HessXU>);
static_assert(std::is_same_v<decltype(&trbo1d_contact_force_local_hess), HessXU>);
static_assert(std::is_same_v<decltype(&trbo1d_contact_kinematics_hess), HessX>);
static_assert(trb_qdd_hess_dim == trb_nx + trb_nu && trbo1d_qdd_hess_dim == 45);
static_assert(trb_contact_kinematics_hess_dim == trb_nx);

/// The sparse variant and its pattern, which the registry does not list.
struct SparseHessian {
  const char* name;  ///< of the dense function, as in the registry
  int dim, nnz;
  const int* rows;
  const int* cols;
  void (*nz)(const double* const* in, double* out);  ///< in = {inputs..., p, w}
};

template <auto Nz>
void callXU(const double* const* in, double* out) {
  Nz(in[0], in[1], in[2], in[3], out);  // x, u, p, w
}
template <auto Nz>
void callX(const double* const* in, double* out) {
  Nz(in[0], in[1], in[2], out);  // x, p, w
}
// clang-format off
#define PEDI_HESS(F, CALL) \
  SparseHessian{#F "_hess", F##_hess_dim, F##_hess_nnz, F##_hess_rows, F##_hess_cols, \
                &CALL<&F##_hess_nz>}
// clang-format on

const std::vector<SparseHessian>& sparseHessians() {
  static const std::vector<SparseHessian> all = {PEDI_HESS(trb_qdd, callXU),
                                                 PEDI_HESS(trb_contact_kinematics, callX),
                                                 PEDI_HESS(trb_contact_acc, callXU),
                                                 PEDI_HESS(trb_contact_force_local, callXU),
                                                 PEDI_HESS(trbo1d_qdd, callXU),
                                                 PEDI_HESS(trbo1d_contact_kinematics, callX),
                                                 PEDI_HESS(trbo1d_contact_acc, callXU),
                                                 PEDI_HESS(trbo1d_contact_force_local, callXU),
                                                 PEDI_HESS(sagittal_qdd, callXU),
                                                 PEDI_HESS(frontal_qdd, callXU)};
  return all;
}
#undef PEDI_HESS

const SparseHessian* findSparse(const std::string& name) {
  for (const auto& s : sparseHessians())
    if (name == s.name) return &s;
  return nullptr;
}

/// Registry indices of the weighted Hessians (whose name ends with `suffix`).
std::vector<int> hessianFunctions(const std::string& suffix = "") {
  std::vector<int> ids;
  for (int i = 0; i < kNumGeneratedFunctions; ++i) {
    const std::string name = kGeneratedFunctions[i].name;
    if (kGeneratedFunctions[i].hessian_of >= 0 && name.size() >= suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      ids.push_back(i);
  }
  return ids;
}

/// One random evaluation point of a Hessian function: its inputs {inputs..., p, w}.
struct Point {
  std::vector<Eigen::VectorXd> in;
  std::vector<const double*> ptrs() const {
    std::vector<const double*> p;
    for (const auto& v : in) p.push_back(v.data());
    return p;
  }
};

class GeneratedHessian : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    hf_ = &kGeneratedFunctions[GetParam()];
    jf_ = &kGeneratedFunctions[hf_->hessian_of];
    name_ = hf_->name;
    params_ = pedi::TrbParams::tron1();
    params_.terrain_normal_W = Eigen::Vector3d(0.1, -0.2, 1.0).normalized();  // tilted terrain
    params_.object_axis_W = Eigen::Vector3d(0.6, 0.8, 0.0);
    params_.wheel_on_object = {true, true};
    p_.resize(kNumParams);
    params_.toArray(p_.data());
    nout_ = jf_->output_sizes[0];
    dim_ = 0;
    for (int k = 1; k < jf_->num_outputs; ++k) dim_ += jf_->input_sizes[jf_->jac_wrt[k - 1]];
  }

  Point sample(pedi::test::Sampler& s) const {
    Point pt;
    for (int k = 0; k < hf_->num_inputs; ++k) {
      if (k == hf_->param_input)
        pt.in.push_back(p_);
      else if (k == hf_->num_inputs - 1)
        pt.in.push_back(s.uniformVec(nout_, -1.0, 1.0));  // w
      else
        pt.in.push_back(s.forFunction(name_, k, hf_->input_sizes[k], params_));
    }
    return pt;
  }

  Eigen::MatrixXd hessian(const Point& pt) const {
    Eigen::MatrixXd H =
        Eigen::MatrixXd::Constant(dim_, dim_, std::numeric_limits<double>::quiet_NaN());
    double* out[1] = {H.data()};
    const auto in = pt.ptrs();
    hf_->eval(in.data(), out);
    return H;
  }

  /// g(z) = J(z)' w from the exact Jacobian function, z = its Jacobian inputs stacked.
  Eigen::VectorXd weightedGradient(const Point& pt) const {
    std::vector<Eigen::VectorXd> outs;
    std::vector<double*> optr;
    for (int k = 0; k < jf_->num_outputs; ++k) outs.emplace_back(jf_->output_sizes[k]);
    for (auto& o : outs) optr.push_back(o.data());
    const auto in = pt.ptrs();  // the Jacobian function takes the leading inputs (no w)
    jf_->eval(in.data(), optr.data());
    const Eigen::VectorXd& w = pt.in.back();
    Eigen::VectorXd g(dim_);
    int off = 0;
    for (int k = 1; k < jf_->num_outputs; ++k) {
      const int n = jf_->input_sizes[jf_->jac_wrt[k - 1]];
      g.segment(off, n) =
          Eigen::Map<const Eigen::MatrixXd>(outs[k].data(), nout_, n).transpose() * w;
      off += n;
    }
    return g;
  }

  /// (input index, entry) of z_j.
  std::pair<int, int> zEntry(int j) const {
    for (int k = 1; k < jf_->num_outputs; ++k) {
      const int wrt = jf_->jac_wrt[k - 1];
      if (j < jf_->input_sizes[wrt]) return {wrt, j};
      j -= jf_->input_sizes[wrt];
    }
    return {-1, -1};
  }

  const GeneratedFunction* hf_ = nullptr;
  const GeneratedFunction* jf_ = nullptr;
  std::string name_;
  pedi::TrbParams params_;
  Eigen::VectorXd p_;
  int nout_ = 0, dim_ = 0;
};

TEST_P(GeneratedHessian, MatchesCentralDifferencesOfWeightedJacobian) {
  ASSERT_EQ(hf_->output_sizes[0], dim_ * dim_);
  ASSERT_EQ(hf_->input_sizes[hf_->num_inputs - 1], nout_);
  pedi::test::Sampler s(4321 + GetParam());
  double worst = 0.0;
  for (int trial = 0; trial < 100; ++trial) {
    const Point pt = sample(s);
    const Eigen::MatrixXd H = hessian(pt);
    ASSERT_FALSE(H.hasNaN()) << name_ << ": not every entry of H was written";
    for (int j = 0; j < dim_; ++j) {
      const auto [arg, idx] = zEntry(j);
      Point pp = pt, pm = pt;
      const double h = 1e-5 * std::max(1.0, std::abs(pt.in[arg](idx)));
      pp.in[arg](idx) += h;
      pm.in[arg](idx) -= h;
      const Eigen::VectorXd fd = (weightedGradient(pp) - weightedGradient(pm)) / (2 * h);
      for (int i = 0; i < dim_; ++i) {
        const double err = std::abs(H(i, j) - fd(i)) / std::max(1.0, std::abs(fd(i)));
        worst = std::max(worst, err);
        ASSERT_LE(err, 1e-6) << name_ << " H(" << i << ", " << j << "): exact " << H(i, j)
                             << " vs FD " << fd(i) << " (trial " << trial << ")";
      }
    }
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", worst);
  RecordProperty("worst_relative_error", buf);
}

TEST_P(GeneratedHessian, IsExactlySymmetricAndLinearInTheWeights) {
  pedi::test::Sampler s(777 + GetParam());
  for (int trial = 0; trial < 20; ++trial) {
    Point pt = sample(s);
    const Eigen::MatrixXd H = hessian(pt);
    for (int j = 0; j < dim_; ++j)
      for (int i = 0; i < j; ++i)
        ASSERT_EQ(H(i, j), H(j, i)) << name_ << " (" << i << "," << j << ")";
    // Sum of the per-output Hessians (unit weights) reproduces the weighted one.
    const Eigen::VectorXd w = pt.in.back();
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(dim_, dim_);
    for (int o = 0; o < nout_; ++o) {
      pt.in.back() = Eigen::VectorXd::Unit(nout_, o);
      sum += w(o) * hessian(pt);
    }
    const double scale = std::max(1.0, H.cwiseAbs().maxCoeff());
    ASSERT_LE((sum - H).cwiseAbs().maxCoeff(), 1e-12 * scale) << name_;
  }
}

TEST_P(GeneratedHessian, SparseVariantAndLowerTrianglePattern) {
  const SparseHessian* sh = findSparse(name_);
  ASSERT_NE(sh, nullptr) << name_ << " has no _hess_nz in the test's table";
  ASSERT_EQ(sh->dim, dim_);
  // Lower triangle, in range, strictly increasing column-major order.
  for (int k = 0; k < sh->nnz; ++k) {
    ASSERT_GE(sh->rows[k], sh->cols[k]) << name_ << " entry " << k << " is above the diagonal";
    ASSERT_LT(sh->rows[k], dim_);
    ASSERT_GE(sh->cols[k], 0);
    if (k > 0) {
      const long prev = long(sh->cols[k - 1]) * dim_ + sh->rows[k - 1];
      ASSERT_LT(prev, long(sh->cols[k]) * dim_ + sh->rows[k]) << name_ << " entry " << k;
    }
  }
  Eigen::MatrixXi in_pattern = Eigen::MatrixXi::Zero(dim_, dim_);
  for (int k = 0; k < sh->nnz; ++k) in_pattern(sh->rows[k], sh->cols[k]) = 1;
  pedi::test::Sampler s(99 + GetParam());
  for (int trial = 0; trial < 20; ++trial) {
    const Point pt = sample(s);
    const Eigen::MatrixXd H = hessian(pt);
    std::vector<double> nz(std::max(sh->nnz, 1));
    const auto in = pt.ptrs();
    sh->nz(in.data(), nz.data());
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(dim_, dim_);
    for (int k = 0; k < sh->nnz; ++k) {
      S(sh->rows[k], sh->cols[k]) = nz[k];
      S(sh->cols[k], sh->rows[k]) = nz[k];
    }
    ASSERT_TRUE(S == H) << name_ << ": _hess_nz scattered over the pattern differs from _hess";
    for (int j = 0; j < dim_; ++j)
      for (int i = j; i < dim_; ++i)
        if (!in_pattern(i, j)) {
          ASSERT_EQ(H(i, j), 0.0) << name_ << " (" << i << "," << j << ")";
        }
  }
}

// qdd is affine in u: the uu block of its Hessian is structurally zero.
class GeneratedQddHessian : public GeneratedHessian {};

TEST_P(GeneratedQddHessian, UUBlockIsStructurallyZero) {
  const int nx = hf_->input_sizes[0], nu = hf_->input_sizes[1];
  ASSERT_EQ(nx + nu, dim_);
  const SparseHessian* sh = findSparse(name_);
  ASSERT_NE(sh, nullptr);
  for (int k = 0; k < sh->nnz; ++k)
    EXPECT_LT(sh->cols[k], nx) << name_ << ": structural non-zero in the uu block at ("
                               << sh->rows[k] << ", " << sh->cols[k] << ")";
  pedi::test::Sampler s(5 + GetParam());
  for (int trial = 0; trial < 10; ++trial)
    EXPECT_TRUE(hessian(sample(s)).bottomRightCorner(nu, nu).isZero(0.0)) << name_;
}

std::string paramName(const ::testing::TestParamInfo<int>& info) {
  return kGeneratedFunctions[info.param].name;
}
INSTANTIATE_TEST_SUITE_P(AllGenerated, GeneratedHessian, ::testing::ValuesIn(hessianFunctions()),
                         paramName);
INSTANTIATE_TEST_SUITE_P(AllGenerated, GeneratedQddHessian,
                         ::testing::ValuesIn(hessianFunctions("_qdd_hess")), paramName);

TEST(GeneratedRegistry, ListsAWeightedHessianForEveryFunctionWithAJacobian) {
  int hess = 0;
  for (int i = 0; i < kNumGeneratedFunctions; ++i) {
    const GeneratedFunction& f = kGeneratedFunctions[i];
    if (f.hessian_of < 0) continue;
    ++hess;
    const GeneratedFunction& jf = kGeneratedFunctions[f.hessian_of];
    EXPECT_EQ(std::string(f.name),
              std::string(jf.name).substr(0, std::string(jf.name).size() - 4) + "_hess");
    EXPECT_EQ(f.num_inputs, jf.num_inputs + 1) << f.name;
    EXPECT_EQ(f.param_input, jf.param_input) << f.name;
    EXPECT_NE(findSparse(f.name), nullptr) << f.name;
  }
  // qdd of 4 models + 3 contact functions x 2 wheeled models (the Euler steps have none).
  EXPECT_EQ(hess, 4 + 2 * 3);
  EXPECT_EQ(hess, int(sparseHessians().size()));
}

}  // namespace
