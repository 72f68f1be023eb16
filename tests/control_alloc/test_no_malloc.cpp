// The DARE solver and every controller run without heap allocation: Eigen's runtime guard
// (EIGEN_RUNTIME_NO_MALLOC, set for this executable) aborts on any Eigen allocation while it
// is disallowed, and the checks below confirm the guard is armed.
#include <catch2/catch.hpp>

#include <Eigen/Core>

#include "auvlos/control/control.hpp"

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "this test needs EIGEN_RUNTIME_NO_MALLOC"
#endif

namespace {
struct NoMallocScope {
  NoMallocScope() { Eigen::internal::set_is_malloc_allowed(false); }
  ~NoMallocScope() { Eigen::internal::set_is_malloc_allowed(true); }
  NoMallocScope(const NoMallocScope&) = delete;
  NoMallocScope& operator=(const NoMallocScope&) = delete;
};
}  // namespace

TEST_CASE("the allocation guard is armed in this executable", "[control][alloc]") {
  NoMallocScope guard;
  CHECK_FALSE(Eigen::internal::is_malloc_allowed());
}

TEMPLATE_TEST_CASE("riccati solve and controller updates do not allocate", "[control][alloc]", float, double) {
  using T = TestType;
  auvlos::HeadingSmc<T> heading;
  auvlos::PitchSmc<T> pitch;
  auvlos::DepthHold<T> depth;
  auvlos::SpeedController<T> speed;
  auvlos::LqrHeading<T> lqr;
  NoMallocScope guard;
  Eigen::Matrix<T, 3, 3> a = Eigen::Matrix<T, 3, 3>::Identity();
  a(0, 1) = T(0.1);
  a(2, 0) = T(0.1);
  const Eigen::Matrix<T, 3, 2> b = Eigen::Matrix<T, 3, 2>::Constant(T(0.05));
  const auto res = auvlos::solveDare<T, 3, 2>(a, b, Eigen::Matrix<T, 3, 3>::Identity(),
                                              Eigen::Matrix<T, 2, 2>::Identity());
  CHECK(res.status == auvlos::Status::kOk);
  typename auvlos::LqrHeading<T>::Params p{};
  p.q_heading_per_rad2 = T(2);
  CHECK(lqr.setParams(p) == auvlos::Status::kOk);
  for (int i = 0; i < 100; ++i) {
    const T t = T(i) * T(0.02);
    CHECK(heading.update(T(1), t, T(0.01), T(0.02)).status == auvlos::Status::kOk);
    CHECK(pitch.update(T(0.1), T(0), T(0), T(0.02)).status == auvlos::Status::kOk);
    CHECK(depth.update(T(10), t, T(0.02)).status == auvlos::Status::kOk);
    CHECK(speed.update(T(1.3), T(1), T(0.02)).status == auvlos::Status::kOk);
    CHECK(lqr.update(T(1), t, T(0.01), T(0.02)).status == auvlos::Status::kOk);
  }
}
