// Sharding: the split is disjoint, complete and stable, and each scheduler's environment gives the
// shard the docs say (docs/command-line.md, "Sharding").
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "app/shard.h"
#include "base/input_error.h"

namespace {

app::Shard from_environment(const std::map<std::string, std::string>& variables, app::ShardOptions options = {}) {
    return app::resolve_shard(options, [&](const char* name) -> const char* {
        const auto found = variables.find(name);
        return found == variables.end() ? nullptr : found->second.c_str();
    });
}

TEST(Shard, BlocksAreDisjointAndCoverEverything) {
    for (uint64_t total : {0u, 1u, 7u, 50u, 200u}) {
        for (uint32_t count : {1u, 2u, 3u, 4u, 9u}) {
            uint64_t next = 0;
            for (uint32_t index = 0; index < count; ++index) {
                const app::ItemRange range = app::shard_range(total, {index, count, "test"});
                EXPECT_EQ(range.begin, next) << total << " items, shard " << index << "/" << count;
                EXPECT_LE(range.end - range.begin, total / count + 1);
                next = range.end;
            }
            EXPECT_EQ(next, total);
        }
    }
    const app::ItemRange second = app::shard_range(10, {1, 4, "test"});
    EXPECT_EQ(second.begin, 2u);
    EXPECT_EQ(second.end, 5u);
}

TEST(Shard, OptionWinsOverTheEnvironment) {
    app::ShardOptions options;
    options.shard = "2/5";
    const app::Shard shard = from_environment({{"SLURM_ARRAY_TASK_ID", "0"}}, options);
    EXPECT_EQ(shard.index, 2u);
    EXPECT_EQ(shard.count, 5u);
    EXPECT_EQ(shard.source, "--shard");
}

TEST(Shard, KubernetesIndexedJob) {
    app::Shard shard = from_environment({{"JOB_COMPLETION_INDEX", "3"}, {"VKPHONG_SHARD_COUNT", "4"}});
    EXPECT_EQ(shard.index, 3u);
    EXPECT_EQ(shard.count, 4u);
    app::ShardOptions options;
    options.shard_count = 8;
    shard = from_environment({{"JOB_COMPLETION_INDEX", "3"}, {"VKPHONG_SHARD_COUNT", "4"}}, options);
    EXPECT_EQ(shard.count, 8u); // --shard-count wins over the variable
    EXPECT_THROW(from_environment({{"JOB_COMPLETION_INDEX", "3"}}), base::InputError);
    EXPECT_THROW(from_environment({{"JOB_COMPLETION_INDEX", "4"}, {"VKPHONG_SHARD_COUNT", "4"}}), base::InputError);
}

TEST(Shard, SlurmArrayFromItsMinimumAndStep) {
    app::Shard shard = from_environment(
        {{"SLURM_ARRAY_TASK_ID", "7"}, {"SLURM_ARRAY_TASK_MIN", "5"}, {"SLURM_ARRAY_TASK_COUNT", "3"}});
    EXPECT_EQ(shard.index, 2u);
    EXPECT_EQ(shard.count, 3u);
    shard = from_environment({{"SLURM_ARRAY_TASK_ID", "6"},
                              {"SLURM_ARRAY_TASK_MIN", "0"},
                              {"SLURM_ARRAY_TASK_COUNT", "4"},
                              {"SLURM_ARRAY_TASK_STEP", "2"}});
    EXPECT_EQ(shard.index, 3u);
    EXPECT_THROW(from_environment({{"SLURM_ARRAY_TASK_ID", "5"},
                                   {"SLURM_ARRAY_TASK_MIN", "0"},
                                   {"SLURM_ARRAY_TASK_COUNT", "4"},
                                   {"SLURM_ARRAY_TASK_STEP", "2"}}),
                 base::InputError);
}

TEST(Shard, NoneMeansEverything) {
    const app::Shard shard = from_environment({});
    EXPECT_EQ(shard.index, 0u);
    EXPECT_EQ(shard.count, 1u);
}

TEST(Shard, BadValuesAreInputErrors) {
    for (const char* text : {"1", "1/0", "-1/4", "a/b", "4/4", "1/4/2"}) {
        app::ShardOptions options;
        options.shard = text;
        EXPECT_THROW(from_environment({}, options), base::InputError) << text;
    }
}

} // namespace
