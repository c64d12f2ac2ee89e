#include "app/diff_reports.h"

#include <array>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/printable.h"

namespace app {
namespace {

using Status = PairResult::Status;

struct Counts {
    size_t pass = 0, fail = 0, missing = 0, extra = 0, error = 0;
    size_t not_passed() const { return fail + missing + extra + error; }
};

Counts count(const std::vector<PairResult>& results) {
    Counts counts;
    for (const PairResult& r : results) {
        switch (r.status) {
        case Status::Pass: ++counts.pass; break;
        case Status::Fail: ++counts.fail; break;
        case Status::Missing: ++counts.missing; break;
        case Status::Extra: ++counts.extra; break;
        case Status::Error: ++counts.error; break;
        }
    }
    return counts;
}

std::string joined(const std::vector<std::string>& parts) {
    std::string out;
    for (const std::string& part : parts)
        out += (out.empty() ? "" : ", ") + part;
    return out;
}

// The metrics as one line, for JUnit failure bodies and the report.
std::string metrics_line(const PairResult& r) {
    const image::CompareMetrics& m = *r.metrics;
    return "size " + std::to_string(r.width) + "x" + std::to_string(r.height) + ", max channel diff " +
           std::to_string(m.max_rgb_diff) + ", max alpha diff " + std::to_string(m.max_alpha_diff) +
           ", bad pixels " + std::to_string(m.bad_pixels) + " (" + format_number(100.0 * m.bad_share) +
           "%), RMSE " + format_number(m.rmse) + ", PSNR " + format_number(m.psnr_db) + " dB, SSIM " +
           format_number(m.ssim);
}

// For XML and HTML text and attribute values alike: printable first, as XML allows neither control
// bytes nor invalid UTF-8 even as character references.
std::string escape_markup(const std::string& text) {
    std::string out;
    for (char c : printable(text)) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\'': out += "&#39;"; break;
        default: out += c;
        }
    }
    return out;
}

// A relative URL: every byte but the unreserved ones and '/' percent-encoded.
std::string url_path(const std::string& path) {
    std::string out;
    for (unsigned char c : path) {
        if (std::isalnum(c) || c == '/' || c == '-' || c == '_' || c == '.' || c == '~') {
            out += static_cast<char>(c);
        } else {
            char code[4];
            std::snprintf(code, sizeof code, "%%%02X", c);
            out += code;
        }
    }
    return out;
}

std::string counts_sentence(const Counts& c, size_t total) {
    return std::to_string(total) + " images: " + std::to_string(c.pass) + " passed, " + std::to_string(c.fail) +
           " failed, " + std::to_string(c.missing) + " missing, " + std::to_string(c.extra) + " extra, " +
           std::to_string(c.error) + " unreadable";
}

constexpr const char* REPORT_STYLE = R"(
body { font-family: sans-serif; margin: 1.5em; background: #fafafa; color: #222; }
.failure { border: 2px solid #c33; background: #fff; margin: 1em 0; padding: 0.8em; }
.failure h3 { margin: 0 0 0.3em; font-family: monospace; }
.status { color: #c33; font-weight: bold; text-transform: uppercase; margin-right: 0.5em; }
.reasons { color: #c33; margin: 0.3em 0; }
.metrics { border-collapse: collapse; font-size: 0.9em; margin: 0.3em 0; }
.metrics td { border: 1px solid #ccc; padding: 2px 6px; }
.images { display: flex; gap: 0.8em; flex-wrap: wrap; }
.images figure { margin: 0; }
.images img { width: 280px; border: 1px solid #888; image-rendering: pixelated; }
figcaption { font-size: 0.85em; color: #555; }
.passes { display: flex; flex-wrap: wrap; gap: 0.5em; }
.pass { margin: 0; width: 168px; }
.pass img { width: 160px; border: 1px solid #6a6; }
.pass figcaption { font-family: monospace; word-break: break-all; }
)";

// The flicker toggle: the "actual" image of a failure swaps with the expected one twice a second,
// in place, so a shift or a colour change shows as motion.
constexpr const char* REPORT_SCRIPT = R"(
document.querySelectorAll('button.flicker').forEach(function (button) {
  var box = button.closest('.failure');
  var img = box.querySelector('img.actual');
  var caption = box.querySelector('figcaption.actual');
  var timer = null;
  button.addEventListener('click', function () {
    if (timer) {
      clearInterval(timer); timer = null;
      img.src = img.dataset.actual; caption.textContent = 'actual';
      button.textContent = 'flicker expected/actual'; return;
    }
    button.textContent = 'stop flicker';
    timer = setInterval(function () {
      var showExpected = caption.textContent === 'actual';
      img.src = showExpected ? img.dataset.expected : img.dataset.actual;
      caption.textContent = showExpected ? 'expected' : 'actual';
    }, 500);
  });
});
)";

// An <img> that records whether it loaded (data-loaded), which the browser test reads; a click
// opens the image at full size.
std::string img_tag(const std::string& css_class, const std::string& src, const std::string& extra = "") {
    return "<a href=\"" + src + "\"><img class=\"" + css_class + "\" src=\"" + src + "\" alt=\"" + css_class +
           "\"" + extra + " onload=\"this.dataset.loaded='true'\" onerror=\"this.dataset.loaded='false'\"></a>";
}

void write_failure(std::ostringstream& html, const PairResult& r, const std::string& folder) {
    const bool has_expected = r.status != Status::Extra;
    const bool has_actual = r.status != Status::Missing;
    html << "<div class=\"failure\" data-status=\"" << status_name(r.status) << "\" data-path=\""
         << escape_markup(r.path) << "\">\n<h3><span class=\"status\">" << status_name(r.status) << "</span>"
         << escape_markup(r.path) << "</h3>\n<p class=\"reasons\">" << escape_markup(joined(r.failures))
         << "</p>\n";
    if (r.metrics) {
        const image::CompareMetrics& m = *r.metrics;
        html << "<table class=\"metrics\"><tr><td>size</td><td>" << r.width << "x" << r.height
             << "</td><td>max channel diff</td><td>" << m.max_rgb_diff << "</td><td>max alpha diff</td><td>"
             << m.max_alpha_diff << "</td><td>bad pixels</td><td>" << m.bad_pixels << " ("
             << format_number(100.0 * m.bad_share) << "%)</td></tr><tr><td>RMSE</td><td>" << format_number(m.rmse)
             << "</td><td>PSNR</td><td>" << format_number(m.psnr_db) << " dB</td><td>SSIM</td><td>"
             << format_number(m.ssim) << "</td><td></td><td></td></tr></table>\n";
    }
    html << "<div class=\"images\">\n";
    const std::string expected_src = folder + "/expected.png";
    const std::string actual_src = folder + "/actual.png";
    if (has_expected)
        html << "<figure>" << img_tag("expected", expected_src) << "<figcaption>expected</figcaption></figure>\n";
    if (has_actual)
        html << "<figure>"
             << img_tag("actual", actual_src,
                        " data-actual=\"" + actual_src + "\" data-expected=\"" + expected_src + "\"")
             << "<figcaption class=\"actual\">actual</figcaption></figure>\n";
    if (r.metrics)
        html << "<figure>" << img_tag("heatmap", folder + "/heatmap.png")
             << "<figcaption>heatmap (black: equal; blue to red: 1 to 255)</figcaption></figure>\n";
    html << "</div>\n";
    if (has_expected && has_actual)
        html << "<button class=\"flicker\">flicker expected/actual</button>\n";
    html << "</div>\n";
}

} // namespace

std::string text_summary(const DirectoryDiff& diff) {
    std::ostringstream out;
    for (const PairResult& r : diff.results) {
        if (r.status == Status::Pass)
            continue;
        std::string label = status_name(r.status);
        for (char& c : label)
            c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        out << label << " " << printable(r.path) << ": " << joined(r.failures) << "\n";
    }
    const Counts counts = count(diff.results);
    out << counts_sentence(counts, diff.results.size()) << "\n" << (counts.not_passed() == 0 ? "PASS" : "FAIL") << "\n";
    return out.str();
}

std::string json_summary(const DirectoryDiff& diff) {
    const Counts c = count(diff.results);
    nlohmann::json images = nlohmann::json::array();
    for (const PairResult& r : diff.results) {
        images.push_back({{"path", r.path},
                          {"status", status_name(r.status)},
                          {"failed", r.failures},
                          {"metrics", r.metrics ? metrics_json(*r.metrics, r.width, r.height, diff.thresholds)
                                                : nlohmann::json(nullptr)},
                          {"seconds", r.seconds}});
    }
    nlohmann::json out = {
        {"expected", diff.expected},
        {"actual", diff.actual},
        {"thresholds", thresholds_json(diff.thresholds)},
        {"summary",
         {{"total", diff.results.size()},
          {"passed", c.pass},
          {"failed", c.fail},
          {"missing", c.missing},
          {"extra", c.extra},
          {"errors", c.error}}},
        {"images", images},
        {"pass", c.not_passed() == 0},
    };
    return dump_json(out) + "\n";
}

std::string junit_xml(const DirectoryDiff& diff) {
    const Counts c = count(diff.results);
    double total_seconds = 0;
    for (const PairResult& r : diff.results)
        total_seconds += r.seconds;
    std::ostringstream xml;
    xml << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    const std::string totals = "tests=\"" + std::to_string(diff.results.size()) + "\" failures=\"" +
                               std::to_string(c.fail + c.missing + c.extra) + "\" errors=\"" +
                               std::to_string(c.error) + "\" time=\"" + format_number(total_seconds) + "\"";
    xml << "<testsuites " << totals << ">\n";
    xml << "<testsuite name=\"vkphong diff " << escape_markup(diff.expected) << " " << escape_markup(diff.actual)
        << "\" " << totals << ">\n";
    for (const PairResult& r : diff.results) {
        xml << "  <testcase classname=\"vkphong.diff\" name=\"" << escape_markup(r.path) << "\" time=\""
            << format_number(r.seconds) << "\"";
        if (r.status == Status::Pass) {
            xml << "/>\n";
            continue;
        }
        const char* element = r.status == Status::Error ? "error" : "failure";
        xml << ">\n    <" << element << " message=\"" << escape_markup(joined(r.failures)) << "\" type=\""
            << status_name(r.status) << "\">" << escape_markup(r.metrics ? metrics_line(r) : joined(r.failures))
            << "</" << element << ">\n  </testcase>\n";
    }
    xml << "</testsuite>\n</testsuites>\n";
    return xml.str();
}

std::string html_report(const DirectoryDiff& diff, const std::string& images_folder) {
    const Counts c = count(diff.results);
    const std::string folder_url = url_path(images_folder);
    std::ostringstream html;
    html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
         << "<title>vkphong diff: " << c.not_passed() << " of " << diff.results.size() << " not passed</title>\n"
         << "<style>" << REPORT_STYLE << "</style>\n</head>\n<body>\n<h1>vkphong diff</h1>\n"
         << "<p class=\"summary\">Expected <code>" << escape_markup(diff.expected) << "</code>, actual <code>"
         << escape_markup(diff.actual) << "</code>: " << counts_sentence(c, diff.results.size())
         << ". The images are in the folder <code>" << escape_markup(images_folder)
         << "/</code> beside this page.</p>\n";
    html << "<section id=\"failures\">\n<h2>Not passed (" << c.not_passed() << ")</h2>\n";
    for (size_t i = 0; i < diff.results.size(); ++i)
        if (diff.results[i].status != Status::Pass)
            write_failure(html, diff.results[i], folder_url + "/" + std::to_string(i));
    html << "</section>\n<section id=\"passes\">\n<h2>Passed (" << c.pass << ")</h2>\n<div class=\"passes\">\n";
    for (size_t i = 0; i < diff.results.size(); ++i) {
        const PairResult& r = diff.results[i];
        if (r.status != Status::Pass)
            continue;
        html << "<figure class=\"pass\" data-path=\"" << escape_markup(r.path) << "\">"
             << img_tag("thumbnail", folder_url + "/" + std::to_string(i) + "/thumbnail.png") << "<figcaption>"
             << escape_markup(r.path) << "</figcaption></figure>\n";
    }
    html << "</div>\n</section>\n<script>" << REPORT_SCRIPT << "</script>\n</body>\n</html>\n";
    return html.str();
}

std::filesystem::path report_images_folder(const std::filesystem::path& report) {
    return report.parent_path() / (report.stem().string() + "_files");
}

} // namespace app
