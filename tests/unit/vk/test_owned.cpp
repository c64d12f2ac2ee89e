// vk::Owned destroys its handle exactly once, wherever ownership moves; checked with a stand-in
// destroy function, so no driver is needed.
#include <vector>

#include <gtest/gtest.h>

#include "vk/owned.h"

namespace {

std::vector<VkFence> destroyed;

void record_destroy(VkDevice, VkFence fence, const VkAllocationCallbacks*) {
    destroyed.push_back(fence);
}

using FakeOwned = vk::Owned<VkFence, record_destroy>;

// Distinct non-null handle values; never dereferenced.
VkFence fake_fence(uintptr_t n) {
    return reinterpret_cast<VkFence>(n);
}

class OwnedTest : public ::testing::Test {
protected:
    void SetUp() override { destroyed.clear(); }
};

TEST_F(OwnedTest, DestroysItsHandleOnceAtScopeEnd) {
    { FakeOwned owned(VK_NULL_HANDLE, fake_fence(1)); }
    EXPECT_EQ(destroyed, std::vector<VkFence>{fake_fence(1)});
}

TEST_F(OwnedTest, AnEmptyOwnerDestroysNothing) {
    { FakeOwned owned; }
    EXPECT_TRUE(destroyed.empty());
}

TEST_F(OwnedTest, MovingTransfersOwnership) {
    {
        FakeOwned first(VK_NULL_HANDLE, fake_fence(1));
        FakeOwned second(std::move(first));
        EXPECT_FALSE(first);
        EXPECT_EQ(second.get(), fake_fence(1));
        EXPECT_TRUE(destroyed.empty());
    }
    EXPECT_EQ(destroyed, std::vector<VkFence>{fake_fence(1)});
}

TEST_F(OwnedTest, AssignmentDestroysTheOldHandleFirst) {
    FakeOwned owned(VK_NULL_HANDLE, fake_fence(1));
    owned = FakeOwned(VK_NULL_HANDLE, fake_fence(2));
    EXPECT_EQ(destroyed, std::vector<VkFence>{fake_fence(1)});
    owned.reset();
    EXPECT_EQ(destroyed, (std::vector<VkFence>{fake_fence(1), fake_fence(2)}));
    EXPECT_FALSE(owned);
}

// Members of a class are destroyed in reverse order of declaration, also when the constructor
// throws after making some of them: the property every owner in vkphong relies on.
TEST_F(OwnedTest, AThrowingConstructorReleasesWhatItMadeInReverse) {
    struct TwoThenThrow {
        FakeOwned a{VK_NULL_HANDLE, fake_fence(1)};
        FakeOwned b{VK_NULL_HANDLE, fake_fence(2)};
        TwoThenThrow() { throw std::runtime_error("third creation failed"); }
    };
    EXPECT_THROW(TwoThenThrow(), std::runtime_error);
    EXPECT_EQ(destroyed, (std::vector<VkFence>{fake_fence(2), fake_fence(1)}));
}

} // namespace
