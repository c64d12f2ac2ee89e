// Splitting a batch's jobs or a sequence's frames across machines: --shard INDEX/COUNT, or the
// environment of a Kubernetes Indexed Job or a Slurm job array (docs/command-line.md, "Sharding").
// Shard INDEX of COUNT gets the contiguous block [INDEX * N / COUNT, (INDEX + 1) * N / COUNT) of N
// items: disjoint, together all of them, the same for the same N, and consecutive jobs on one model
// stay together.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "app/cli_fwd.h"

namespace app {

struct ShardOptions {
    std::string shard;                  // "INDEX/COUNT", INDEX from 0
    std::optional<uint32_t> shard_count; // with JOB_COMPLETION_INDEX
};

struct Shard {
    uint32_t index = 0;
    uint32_t count = 1;
    std::string source; // where it came from, for messages: "--shard", "JOB_COMPLETION_INDEX", ...
};

struct ItemRange {
    uint64_t begin = 0;
    uint64_t end = 0;
};

void add_shard_options(CLI::App& command, ShardOptions& options);

// --shard when given, else JOB_COMPLETION_INDEX (count: --shard-count or VKPHONG_SHARD_COUNT), else
// SLURM_ARRAY_TASK_ID (with SLURM_ARRAY_TASK_MIN, SLURM_ARRAY_TASK_COUNT, SLURM_ARRAY_TASK_STEP),
// else the whole (0/1). `environment` looks a variable up (nullptr: unset). Throws base::InputError.
Shard resolve_shard(const ShardOptions& options,
                    const std::function<const char*(const char*)>& environment);

ItemRange shard_range(uint64_t total, const Shard& shard);

} // namespace app
