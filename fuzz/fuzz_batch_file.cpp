// libFuzzer target: the job file of `vkphong batch` (JSON version 1, docs/batch-file.md), read as
// batch reads it: jobs resolved against the file's folder and an output folder, outputs compared
// as the files they name.
#include <cstddef>
#include <cstdint>

#include "app/batch_jobs.h"
#include "base/input_error.h"
#include "fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::filesystem::path jobs = fuzz::write_input_file("jobs.json", data, size);
    try {
        app::parse_batch_file(jobs, app::SceneOptions{}, fuzz::temp_folder() / "out");
    } catch (const base::InputError&) {
        // Bad input is reported this way (exit 2); any other exception is a finding.
    }
    return 0;
}
