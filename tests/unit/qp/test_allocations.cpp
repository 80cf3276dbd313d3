// solve() must not allocate once the workspace and result are sized. This binary replaces the
// global operator new / delete and, because Eigen allocates through std::malloc, also malloc,
// calloc, realloc and the aligned variants (forwarding to glibc's __libc_* entry points), and
// counts every call made while a CountAllocations guard is alive.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "mato/qp/qp.hpp"
#include "random_qp.hpp"

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* pointer, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* pointer);
}

namespace {

std::atomic<bool> counting{false};
std::atomic<long> allocations{0};

// Out of line so that a debugger can break on it to see who allocated.
[[gnu::noinline]] void counted_allocation() { allocations.fetch_add(1, std::memory_order_relaxed); }

void note_allocation() {
  if (counting.load(std::memory_order_relaxed)) counted_allocation();
}

}  // namespace

extern "C" {
void* malloc(std::size_t size) {
  note_allocation();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  note_allocation();
  return __libc_calloc(count, size);
}
void* realloc(void* pointer, std::size_t size) {
  note_allocation();
  return __libc_realloc(pointer, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  note_allocation();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  note_allocation();
  *out = __libc_memalign(alignment, size);
  return *out == nullptr ? ENOMEM : 0;
}
void free(void* pointer) { __libc_free(pointer); }
}

void* operator new(std::size_t size) {
  note_allocation();
  if (void* p = __libc_malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new(std::size_t size, std::align_val_t alignment) {
  note_allocation();
  if (void* p = __libc_memalign(static_cast<std::size_t>(alignment), size == 0 ? 1 : size))
    return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return operator new(size, alignment);
}
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { __libc_free(p); }

namespace mato::qp::testing {
namespace {

// Counts allocations during its lifetime.
class CountAllocations {
 public:
  CountAllocations() {
    allocations = 0;
    counting = true;
  }
  ~CountAllocations() { counting = false; }
  long count() const { return allocations.load(); }
};

TEST(QpAllocations, CounterSeesEigenAndNew) {
  long eigen = 0, plain = 0;
  {
    CountAllocations guard;
    VecX v(1000);
    v.setOnes();
    eigen = guard.count();
    int* p = new int(3);
    plain = guard.count() - eigen;
    delete p;
  }
  EXPECT_GE(eigen, 1);
  EXPECT_GE(plain, 1);
}

void expect_no_allocation(const Problem& p, const ActiveSet* guess, Workspace& ws, Result& result,
                          Status expected, const char* what) {
  Status status;
  long count = 0;
  {
    CountAllocations guard;
    status = guess != nullptr ? solve(p, {}, *guess, ws, result) : solve(p, {}, ws, result);
    count = guard.count();
  }
  EXPECT_EQ(status, expected) << what << ": " << describe(result);
  EXPECT_EQ(count, 0) << what;
}

TEST(QpAllocations, MpcTicksColdAndWarm) {
  for (int horizon : {5, 20}) {
    const MpcScenario scenario(3, horizon);
    const int n = scenario.num_variables(), m = scenario.num_constraints();
    Workspace ws(n, m);
    Result result(n, m);
    ActiveSet guess;
    guess.resize(n, m);
    Problem p;
    for (int tick = 0; tick < 4; ++tick) {
      scenario.problem_at(tick, p);
      expect_no_allocation(p, nullptr, ws, result, Status::Solved, "mpc cold");
      guess = result.active;  // copy assignment between equal sizes reuses the storage
      expect_no_allocation(p, &guess, ws, result, Status::Solved, "mpc warm");
      expect_no_allocation(p, &result.active, ws, result, Status::Solved, "mpc warm aliasing");
    }
  }
}

TEST(QpAllocations, EveryOutcome) {
  Rng rng(5);
  RandomQpShape shape;
  shape.n = 60;
  shape.m = 90;
  shape.fixed_fraction = 0.1;
  const int n = shape.n, m = shape.m;
  Workspace ws(n, m);
  Result result(n, m);

  const Problem feasible = random_feasible_qp(rng, shape);
  expect_no_allocation(feasible, nullptr, ws, result, Status::Solved, "dense cold");
  expect_no_allocation(feasible, &result.active, ws, result, Status::Solved, "dense warm");

  const Problem infeasible = random_infeasible_qp(rng, shape, Contradiction::SumOfRows);
  expect_no_allocation(infeasible, nullptr, ws, result, Status::PrimalInfeasible, "infeasible");
  const Problem constant = random_infeasible_qp(rng, shape, Contradiction::EmptyConstantRow);
  expect_no_allocation(constant, nullptr, ws, result, Status::PrimalInfeasible, "constant row");

  Problem semidefinite = feasible;
  semidefinite.P.setZero();
  semidefinite.x_min.setConstant(-2.0);
  semidefinite.x_max.setConstant(2.0);
  expect_no_allocation(semidefinite, nullptr, ws, result, Status::Solved, "linear program");
  Problem unbounded = semidefinite;
  unbounded.x_max.setConstant(std::numeric_limits<double>::infinity());
  unbounded.x_min.setConstant(-std::numeric_limits<double>::infinity());
  unbounded.l.setConstant(-std::numeric_limits<double>::infinity());
  unbounded.u.setConstant(std::numeric_limits<double>::infinity());
  expect_no_allocation(unbounded, nullptr, ws, result, Status::DualInfeasible, "unbounded");

  Problem invalid = feasible;
  invalid.C(4, 5) = std::numeric_limits<double>::quiet_NaN();
  expect_no_allocation(invalid, nullptr, ws, result, Status::InvalidInput, "invalid");

  Settings few;
  few.max_iterations = 3;
  long count = 0;
  {
    CountAllocations guard;
    solve(feasible, few, ws, result);
    count = guard.count();
  }
  EXPECT_EQ(result.status, Status::IterationLimit);
  EXPECT_EQ(count, 0);

  ActiveSet guess;
  guess.resize(n, m);
  {
    CountAllocations guard;
    active_set_at(feasible, result.x, 1e-9, guess);
    count = guard.count();
  }
  EXPECT_EQ(count, 0);
}

}  // namespace
}  // namespace mato::qp::testing
