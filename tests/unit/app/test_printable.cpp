#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "app/printable.h"

namespace {

using app::dump_json;
using app::printable;

TEST(Printable, KeepsValidUtf8AndEscapesWhatCouldBreakALine) {
    EXPECT_EQ(printable("plain/name.png"), "plain/name.png");
    EXPECT_EQ(printable("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80"), "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80");
    EXPECT_EQ(printable("a\nPASS b"), "a\\nPASS b");
    EXPECT_EQ(printable("tab\tcr\r"), "tab\\tcr\\r");
    EXPECT_EQ(printable("back\\slash"), "back\\\\slash");
    EXPECT_EQ(printable(std::string("\x01\x1F\x7F", 3)), "\\x01\\x1F\\x7F");
}

TEST(Printable, EscapesEveryByteOfInvalidUtf8) {
    EXPECT_EQ(printable("\xFF"), "\\xFF");
    EXPECT_EQ(printable("\xC3"), "\\xC3");                 // a sequence cut short
    EXPECT_EQ(printable("\xC0\xAF"), "\\xC0\\xAF");        // overlong '/'
    EXPECT_EQ(printable("\xED\xA0\x80"), "\\xED\\xA0\\x80"); // a surrogate
    EXPECT_EQ(printable("\xF4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80"); // past U+10FFFF
    EXPECT_EQ(printable("ok\xE2\x82"), "ok\\xE2\\x82");
}

TEST(DumpJson, ReplacesInvalidBytesAndKeepsValidStrings) {
    const nlohmann::json value = {{"bad", "a\xFF" "b"}, {"good", "caf\xC3\xA9\n"}};
    EXPECT_EQ(dump_json(value), "{\n  \"bad\": \"a\xEF\xBF\xBD" "b\",\n  \"good\": \"caf\xC3\xA9\\n\"\n}");
}

} // namespace
