// The gradient checker of the element tests (gradient_check.hpp) sees a wrong
// Jacobian and an unwritten output.
#include <doctest/doctest.h>

#include "element_test_support.hpp"
#include "gradient_check.hpp"

using namespace rub;
using rub::testing::at_angle;
using rub::testing::check_gradients;

namespace {
// A spring whose analytic Jacobian is wrong by a factor of two: the checker must see it.
class WrongSpring final : public Element {
 public:
  std::span<const Index> dofs() const override { return {&dof_, 1}; }
  Traits traits() const override { return {}; }
  Status evaluate(const Step&, ConstVec q, ConstVec, const History*, Vec force, Mat* dfdq,
                  Mat* dfdv, History*) const override {
    force[0] = -3.0 * q[0];
    if (dfdq) (*dfdq)(0, 0) = -6.0;
    if (dfdv) (*dfdv)(0, 0) = 0.0;
    return Status::ok;
  }

 private:
  Index dof_ = 0;
};
// One that forgets to write dfdv.
class ForgetfulSpring final : public Element {
 public:
  std::span<const Index> dofs() const override { return {&dof_, 1}; }
  Traits traits() const override { return {}; }
  Status evaluate(const Step&, ConstVec q, ConstVec, const History*, Vec force, Mat* dfdq, Mat*,
                  History*) const override {
    force[0] = -3.0 * q[0];
    if (dfdq) (*dfdq)(0, 0) = -3.0;
    return Status::ok;
  }

 private:
  Index dof_ = 0;
};
}  // namespace

TEST_CASE("the gradient checker catches a wrong Jacobian and an unwritten output") {
  Eigen::VectorXd q(1), v(1);
  q << 0.3;
  v << 0.0;
  const auto wrong = check_gradients(WrongSpring(), at_angle(0.0), q, v);
  CHECK(wrong.dfdq_error > 0.4);
  CHECK_FALSE(wrong.ok(1e-6));
  const auto forgetful = check_gradients(ForgetfulSpring(), at_angle(0.0), q, v);
  CHECK_FALSE(forgetful.outputs_written);
  CHECK_FALSE(forgetful.ok(1e-6));
}
