#include "app/dir_diff.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <fstream>
#include <iterator>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <utility>

#include <sys/stat.h>

#include "app/exit_codes.h"
#include "base/input_error.h"
#include "base/input_file.h"
#include "base/output_file.h"
#include "base/stopwatch.h"
#include "image/image_file.h"

namespace app {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t THUMBNAIL_WIDTH = 160;

bool is_png_name(const fs::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension == ".png";
}

// The identity of the folder at `path` (links followed); nullopt when it cannot be read.
std::optional<std::pair<dev_t, ino_t>> folder_identity(const fs::path& path) {
    struct stat status {};
    if (::stat(path.c_str(), &status) != 0)
        return std::nullopt;
    return std::pair(status.st_dev, status.st_ino);
}

// Relative path (with '/') of every PNG under `root`, following links to folders. Each folder is
// entered once, by the first path that reaches it, so links back up the tree (a link to "." or
// to a parent) cannot make the walk endless.
std::vector<std::string> list_pngs(const fs::path& root) {
    std::error_code error;
    if (!fs::is_directory(root, error))
        throw base::InputError(root.string() + ": not a folder");
    std::vector<std::string> paths;
    std::set<std::pair<dev_t, ino_t>> entered;
    if (auto identity = folder_identity(root))
        entered.insert(*identity);
    fs::recursive_directory_iterator it(root, fs::directory_options::follow_directory_symlink, error);
    for (; !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
        if (it->is_directory(error)) {
            const auto identity = folder_identity(it->path());
            if (!identity || !entered.insert(*identity).second)
                it.disable_recursion_pending();
            continue;
        }
        if (!error && it->is_regular_file(error) && is_png_name(it->path()))
            paths.push_back(fs::relative(it->path(), root).generic_string());
    }
    if (error)
        throw base::InputError(root.string() + ": cannot list folder (" + error.message() + ")");
    return paths;
}

// A box-filtered copy at most THUMBNAIL_WIDTH wide, for the report's list of passes.
image::Rgba8Image thumbnail(const image::Rgba8Image& source) {
    const uint32_t step = std::max(1u, (source.width + THUMBNAIL_WIDTH - 1) / THUMBNAIL_WIDTH);
    image::Rgba8Image out;
    out.width = std::max(1u, source.width / step);
    out.height = std::max(1u, source.height / step);
    out.pixels.resize(size_t{out.width} * out.height * 4);
    for (uint32_t y = 0; y < out.height; ++y)
        for (uint32_t x = 0; x < out.width; ++x)
            for (uint32_t c = 0; c < 4; ++c) {
                uint32_t sum = 0;
                uint32_t count = 0;
                for (uint32_t sy = y * step; sy < std::min(source.height, (y + 1) * step); ++sy)
                    for (uint32_t sx = x * step; sx < std::min(source.width, (x + 1) * step); ++sx, ++count)
                        sum += source.pixels[(size_t{sy} * source.width + sx) * 4 + c];
                out.pixels[(size_t{y} * out.width + x) * 4 + c] = static_cast<uint8_t>(sum / count);
            }
    return out;
}

std::optional<std::string> file_bytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return std::nullopt;
    return std::string(std::istreambuf_iterator<char>(in), {});
}

bool same_bytes(const fs::path& a, const fs::path& b) {
    std::error_code error;
    if (fs::file_size(a, error) != fs::file_size(b, error) || error)
        return false;
    const std::optional<std::string> first = file_bytes(a);
    return first && first == file_bytes(b);
}

struct Pair {
    std::string path;
    bool in_expected = false;
    bool in_actual = false;
    size_t actual_folder = 0; // which actual folder holds it, when in_actual
};

class PairComparer {
public:
    PairComparer(const fs::path& expected, const std::vector<fs::path>& actual, const DiffThresholds& thresholds,
                 const std::optional<ReportImages>& report_images)
        : expected_(expected), actual_(actual), thresholds_(thresholds), report_images_(report_images) {}

    PairResult compare(const Pair& pair, size_t index) const {
        base::Stopwatch watch;
        PairResult result;
        result.path = pair.path;
        const fs::path folder = report_images_ ? report_images_->folder / std::to_string(index) : fs::path();
        if (report_images_)
            fs::create_directories(folder);
        if (!pair.in_actual || !pair.in_expected) {
            result.status = pair.in_actual ? PairResult::Status::Extra : PairResult::Status::Missing;
            result.failures.push_back(pair.in_actual           ? "not in the expected folder"
                                      : actual_.size() == 1 ? "not in the actual folder"
                                                            : "not in any of the " + std::to_string(actual_.size()) +
                                                                  " actual folders");
            if (report_images_)
                copy_sources(pair, folder);
        } else {
            judge_pair(result, pair, folder);
        }
        result.seconds = watch.seconds();
        return result;
    }

private:
    void judge_pair(PairResult& result, const Pair& pair, const fs::path& folder) const {
        const fs::path& actual_root = actual_[pair.actual_folder];
        image::Rgba8Image a;
        std::optional<image::Rgba8Image> actual; // empty: the same file as `a`'s, byte for byte
        try {
            a = image::read_png(expected_ / result.path);
            // Most pairs in CI are the same file byte for byte: decode it once and compare it with itself.
            if (!same_bytes(expected_ / result.path, actual_root / result.path))
                actual = image::read_png(actual_root / result.path);
            if (actual && (a.width != actual->width || a.height != actual->height))
                throw base::InputError("sizes differ: " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                                       " vs " + std::to_string(actual->width) + "x" + std::to_string(actual->height));
        } catch (const base::InputError& e) {
            result.status = PairResult::Status::Error;
            result.failures.push_back(e.what());
            if (report_images_)
                copy_sources(pair, folder);
            return;
        }
        const image::Rgba8Image& b = actual ? *actual : a;
        result.width = a.width;
        result.height = a.height;
        result.metrics = image::compare_images(a, b, thresholds_.threshold);
        result.failures = judge(*result.metrics, thresholds_);
        result.status = result.failures.empty() ? PairResult::Status::Pass : PairResult::Status::Fail;
        if (!report_images_)
            return;
        if (result.status == PairResult::Status::Pass) {
            image::write_png(folder / "thumbnail.png", thumbnail(b));
        } else {
            copy_sources(pair, folder);
            image::write_png(folder / "heatmap.png", image::difference_heatmap(a, b));
        }
    }

    void copy_sources(const Pair& pair, const fs::path& folder) const {
        // Through the one output writer, so that what is already at the copy's path is treated
        // as at any output (a read-only file is refused). An unreadable source is already this
        // pair's failure.
        const auto copy = [&](const fs::path& from, const char* name) {
            std::optional<base::InputFile> source = base::InputFile::open(from);
            std::vector<uint8_t> bytes;
            if (!source || !source->read_all(bytes))
                return;
            base::OutputFile copied(folder / name);
            copied.write(bytes);
            copied.commit();
        };
        if (pair.in_expected)
            copy(expected_ / pair.path, "expected.png");
        if (pair.in_actual)
            copy(actual_[pair.actual_folder] / pair.path, "actual.png");
    }

    fs::path expected_;
    const std::vector<fs::path>& actual_;
    const DiffThresholds& thresholds_;
    const std::optional<ReportImages>& report_images_;
};

} // namespace

const char* status_name(PairResult::Status status) {
    switch (status) {
    case PairResult::Status::Pass: return "pass";
    case PairResult::Status::Fail: return "fail";
    case PairResult::Status::Missing: return "missing";
    case PairResult::Status::Extra: return "extra";
    case PairResult::Status::Error: return "error";
    }
    return "error";
}

std::vector<PairResult> compare_directories(const fs::path& expected, const std::vector<fs::path>& actual,
                                            const DiffThresholds& thresholds,
                                            const std::optional<ReportImages>& report_images) {
    std::map<std::string, Pair> by_path; // sorted, so results and report folders are stable
    for (const std::string& path : list_pngs(expected))
        by_path[path] = {path, true, false};
    const bool shards = actual.size() > 1;
    for (size_t folder = 0; folder < actual.size(); ++folder) {
        std::error_code error;
        if (shards && !fs::exists(actual[folder], error))
            throw base::InputError(actual[folder].string() + ": no such folder (one of the " +
                                   std::to_string(actual.size()) + " actual folders)");
        const std::vector<std::string> listed = list_pngs(actual[folder]);
        if (shards && listed.empty())
            throw base::InputError(actual[folder].string() + ": no PNG in this folder (one of the " +
                                   std::to_string(actual.size()) + " actual folders)");
        for (const std::string& path : listed) {
            Pair& pair = by_path[path];
            if (pair.in_actual)
                throw base::InputError(path + ": in two actual folders, " + actual[pair.actual_folder].string() +
                                       " and " + actual[folder].string());
            pair.path = path;
            pair.in_actual = true;
            pair.actual_folder = folder;
        }
    }
    std::vector<Pair> pairs;
    for (auto& [path, pair] : by_path)
        pairs.push_back(pair);

    const PairComparer comparer(expected, actual, thresholds, report_images);
    std::vector<PairResult> results(pairs.size());
    std::atomic<size_t> next{0};
    std::exception_ptr failure; // the first error that is not one pair's (a report file not written)
    std::mutex failure_mutex;
    const auto work = [&] {
        for (size_t i = next++; i < pairs.size(); i = next++) {
            try {
                results[i] = comparer.compare(pairs[i], i);
            } catch (...) {
                std::lock_guard lock(failure_mutex);
                if (!failure)
                    failure = std::current_exception();
                next = pairs.size(); // stop the other workers early
            }
        }
    };
    const size_t workers = std::clamp<size_t>(std::thread::hardware_concurrency(), 1, std::max<size_t>(1, pairs.size()));
    std::vector<std::thread> threads;
    for (size_t i = 1; i < workers; ++i)
        threads.emplace_back(work);
    work();
    for (std::thread& thread : threads)
        thread.join();
    if (failure)
        std::rethrow_exception(failure);
    return results;
}

int directory_exit_code(const std::vector<PairResult>& results) {
    int code = EXIT_OK;
    for (const PairResult& result : results) {
        if (result.status == PairResult::Status::Error)
            return EXIT_BAD_INPUT;
        if (result.status != PairResult::Status::Pass)
            code = EXIT_IMAGES_DIFFER;
    }
    return code;
}

} // namespace app
