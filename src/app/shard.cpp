#include "app/shard.h"

#include <CLI/CLI.hpp>

#include "base/decimal.h"
#include "base/input_error.h"

namespace app {
namespace {

constexpr uint32_t MAX_SHARDS = 1000000;

// `count`, read from `text`, when it is a number from min to MAX_SHARDS; else the error naming `name`.
uint32_t count_in_range(std::optional<uint32_t> count, const std::string& text, const std::string& name,
                        uint32_t min) {
    if (!count || *count < min || *count > MAX_SHARDS)
        throw base::InputError(name + ": expected a whole number from " + std::to_string(min) + " to " +
                               std::to_string(MAX_SHARDS) + ", got '" + text + "'");
    return *count;
}

uint32_t parse_count(const std::string& text, const std::string& name, uint32_t min) {
    return count_in_range(base::parse_digits(text, 7), text, name, min);
}

Shard checked(Shard shard) {
    if (shard.index >= shard.count)
        throw base::InputError(shard.source + ": shard index " + std::to_string(shard.index) +
                               " is not below the shard count " + std::to_string(shard.count));
    return shard;
}

} // namespace

void add_shard_options(CLI::App& command, ShardOptions& options) {
    command.add_option("--shard", options.shard,
                       "do only part INDEX/COUNT of the work (INDEX from 0), e.g. 2/4; default: from "
                       "JOB_COMPLETION_INDEX or SLURM_ARRAY_TASK_ID, else all of it");
    command.add_option("--shard-count", options.shard_count,
                       "the shard count of a Kubernetes Indexed Job (also VKPHONG_SHARD_COUNT)")
        ->check(CLI::Range(1u, MAX_SHARDS));
}

Shard resolve_shard(const ShardOptions& options, const std::function<const char*(const char*)>& environment) {
    if (!options.shard.empty()) {
        const std::optional<std::pair<uint32_t, uint32_t>> shard = base::parse_digit_pair(options.shard, '/', 7);
        if (!shard)
            throw base::InputError("--shard: expected INDEX/COUNT such as 0/4, got '" + options.shard + "'");
        const size_t slash = options.shard.find('/');
        return checked({count_in_range(shard->first, options.shard.substr(0, slash), "--shard", 0),
                        count_in_range(shard->second, options.shard.substr(slash + 1), "--shard", 1), "--shard"});
    }
    if (const char* index = environment("JOB_COMPLETION_INDEX")) {
        uint32_t count = 0;
        if (options.shard_count) {
            count = *options.shard_count;
        } else if (const char* variable = environment("VKPHONG_SHARD_COUNT")) {
            count = parse_count(variable, "VKPHONG_SHARD_COUNT", 1);
        } else {
            throw base::InputError("JOB_COMPLETION_INDEX is set but not the shard count: give --shard-count N or "
                                   "VKPHONG_SHARD_COUNT=N (the Job's completions)");
        }
        return checked({parse_count(index, "JOB_COMPLETION_INDEX", 0), count, "JOB_COMPLETION_INDEX"});
    }
    if (options.shard_count)
        throw base::InputError("--shard-count: only with JOB_COMPLETION_INDEX (a Kubernetes Indexed Job)");
    if (const char* id = environment("SLURM_ARRAY_TASK_ID")) {
        const char* min = environment("SLURM_ARRAY_TASK_MIN");
        const char* count = environment("SLURM_ARRAY_TASK_COUNT");
        if (!min || !count)
            throw base::InputError("SLURM_ARRAY_TASK_ID is set without SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT");
        const char* step_text = environment("SLURM_ARRAY_TASK_STEP");
        const uint32_t step = step_text ? parse_count(step_text, "SLURM_ARRAY_TASK_STEP", 1) : 1;
        const uint32_t task = parse_count(id, "SLURM_ARRAY_TASK_ID", 0);
        const uint32_t first = parse_count(min, "SLURM_ARRAY_TASK_MIN", 0);
        if (task < first || (task - first) % step != 0)
            throw base::InputError("SLURM_ARRAY_TASK_ID " + std::to_string(task) + " is not in the array from " +
                                   std::to_string(first) + " in steps of " + std::to_string(step));
        return checked({(task - first) / step, parse_count(count, "SLURM_ARRAY_TASK_COUNT", 1), "SLURM_ARRAY_TASK_ID"});
    }
    return {};
}

ItemRange shard_range(uint64_t total, const Shard& shard) {
    return {total * shard.index / shard.count, total * (shard.index + 1) / shard.count};
}

} // namespace app
