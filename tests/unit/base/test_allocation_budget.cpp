#include <gtest/gtest.h>

#include <memory>
#include <new>
#include <thread>
#include <vector>

#include "base/allocation_budget.h"

namespace {

using base::AllocationBudget;

TEST(AllocationBudget, RefusesTheRequestThatGoesPast) {
    AllocationBudget budget(1000);
    std::vector<char> first(600);
    EXPECT_EQ(budget.refused_bytes(), 0u);
    EXPECT_THROW(std::vector<char>(401), std::bad_alloc); // 600 + 401 > 1000
    EXPECT_EQ(budget.refused_bytes(), 401u);
    std::vector<char> fits(400); // what is left is still served
    EXPECT_THROW(std::make_unique<char[]>(1), std::bad_alloc); // new[] counts too
    EXPECT_EQ(new (std::nothrow) char, nullptr);                // and the nothrow forms
    EXPECT_EQ(budget.refused_bytes(), 401u); // the first refusal is the one reported
}

TEST(AllocationBudget, FreesAreNotCreditedBack) {
    AllocationBudget budget(1000);
    for (int i = 0; i < 2; ++i) {
        std::vector<char> block(500);
    }
    EXPECT_THROW(std::vector<char>(1), std::bad_alloc);
}

TEST(AllocationBudget, OnlyItsThreadAndOnlyItsScope) {
    {
        AllocationBudget budget(4096); // the thread's own start-up state is allocated here
        std::thread other([] { std::vector<char> big(1 << 20); });
        other.join();
        EXPECT_EQ(budget.refused_bytes(), 0u);
    }
    std::vector<char> after(1 << 20);
    AllocationBudget next(10); // a new budget starts from its own amount
    EXPECT_EQ(next.refused_bytes(), 0u);
}

} // namespace
