// (e) compute() of row_collapse and svd_collapse allocates nothing (linked with
// opspace_alloc_counter, which counts every operator new of the process).
#include <gtest/gtest.h>

#include "alloc_check.hpp"
#include "strategy_fixture.hpp"

namespace opspace::test {
namespace {

using Overrides = std::vector<std::pair<std::string, ParamValue>>;

TEST(Allocation, CollapseStrategiesComputeWithoutAllocating) {
  ASSERT_EQ(allocationCountingEnabled(), test::kCountsAllocations);
  std::mt19937 rng(11);
  std::vector<std::unique_ptr<Cycle>> cycles;  // regular and singular states, built up front
  for (int i = 0; i < 4; ++i)
    cycles.push_back(std::make_unique<Cycle>(regularQ(rng), randomVec6(rng, 1.0)));
  for (const Pose& p : singularPoses()) {
    cycles.push_back(std::make_unique<Cycle>(p.q, randomVec6(rng, 1.0)));
    Vec6 q = p.q;  // inside the blend ramps
    q[4] = 0.13;
    q[2] += 0.09;
    cycles.push_back(std::make_unique<Cycle>(q, randomVec6(rng, 1.0)));
  }
  for (auto& c : cycles) c->target = randomTarget(rng, c->data);

  std::vector<std::pair<std::string, std::unique_ptr<Strategy>>> strategies;
  strategies.emplace_back(
      "row_collapse", makeStrategy<strategies::RowCollapse>(Overrides{{"report_sigma_min", true}}));
  strategies.emplace_back("row_collapse blend",
                          makeStrategy<strategies::RowCollapse>(Overrides{{"blend", true}}));
  strategies.emplace_back("svd_collapse", makeStrategy<strategies::SvdCollapse>());
  strategies.emplace_back(
      "svd_collapse inertia",
      makeStrategy<strategies::SvdCollapse>(Overrides{{"decomposition", std::string("inertia")}}));
  strategies.emplace_back("svd_collapse blend",
                          makeStrategy<strategies::SvdCollapse>(Overrides{{"blend", true}}));

  for (auto& [name, s] : strategies) {
    SCOPED_TRACE(name);
    StrategyOutput out;
    decideAndCompute(*s, cycles[0]->input(), out);  // warm-up
    int singular = 0;
    const std::uint64_t before = allocationCount();
    for (int i = 0; i < 100; ++i) {  // regular, singular, in the ramps, entering and leaving
      const Cycle& c = *cycles[static_cast<std::size_t>(i) % cycles.size()];
      decideAndCompute(
          *s, c.input(i % 2 ? NullSpaceCompensation::kFull : NullSpaceCompensation::kTaskOnly),
          out);
      singular += out.rows_removed > 0 ? 1 : 0;
    }
    const std::uint64_t after = allocationCount();
    EXPECT_EQ(after, before);
    void* volatile probe = ::operator new(16);  // the counter does see an allocation
    ::operator delete(probe);
    if (kCountsAllocations) {
      EXPECT_GT(allocationCount(), after);
    }
    EXPECT_GT(singular, 30);
  }
}

}  // namespace
}  // namespace opspace::test
