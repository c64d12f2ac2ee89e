#include <gtest/gtest.h>

#include <memory>
#include <new>
#include <thread>
#include <vector>

#include "base/allocation_budget.h"

namespace {

using base::AllocationBudget;

class Budget : public testing::Test {
protected:
    void SetUp() override {
        if (!AllocationBudget::enforced()) {
            GTEST_SKIP() << "this build's operator new is the sanitizer runtime's own";
        }
    }
};

TEST_F(Budget, RefusesTheRequestThatGoesPast) {
    AllocationBudget budget(1000);
    std::vector<char> first(600);
    EXPECT_EQ(budget.refused_bytes(), 0u);
    EXPECT_THROW(std::vector<char>(401), std::bad_alloc); // 600 + 401 > 1000
    EXPECT_EQ(budget.refused_bytes(), 401u);
    std::vector<char> fits(400); // what is left is still served
    EXPECT_THROW(std::make_unique<char[]>(1), std::bad_alloc); // new[] counts too
    EXPECT_EQ(budget.refused_bytes(), 401u); // the first refusal is the one reported
}

TEST_F(Budget, FreesAreNotCreditedBack) {
    AllocationBudget budget(1000);
    for (int i = 0; i < 2; ++i) {
        std::vector<char> block(500);
    }
    EXPECT_THROW(std::vector<char>(1), std::bad_alloc);
}

TEST_F(Budget, OnlyItsThreadAndOnlyItsScope) {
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
