// CSV and markdown writers, number formatting, mark_front.
#include "runtime/tradeoff/report.h"
#include "sweep_table.h"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

namespace lobe::tradeoff {
namespace {

using namespace test;

TEST(Report, FormatNumber) {
    EXPECT_EQ(format_number(0.123456789), "0.123457");
    EXPECT_EQ(format_number(1234567.0), "1.23457e+06");
    EXPECT_EQ(format_number(12.5), "12.5");
    EXPECT_EQ(format_number(0), "0");
    EXPECT_EQ(format_number(INFINITY), "inf");
    EXPECT_EQ(format_number(-INFINITY), "-inf");
    EXPECT_EQ(format_number(std::nan("")), "nan");
}

TEST(Report, CsvHeaderAndRows) {
    Table t = sweep_table();
    std::string csv = write_csv(t);
    std::string header =
        "config,env_samples,env_scheme,spp,shading,tessellation,math,time_ms,rmse,max_abs,psnr,ssim\n";
    ASSERT_EQ(csv.substr(0, header.size()), header);
    EXPECT_NE(csv.find("\nreference,,,64,,,double,900,0,0,inf,1\n"), std::string::npos) << csv;
    EXPECT_NE(csv.find("\nspp=4,,,4,,,exact,40,0.04,0.16,27.9588,0.96\n"), std::string::npos) << csv;
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 7);
}

TEST(Report, CsvQuotesFieldsRfc4180) {
    Table t;
    Row r;
    r.config = "a,b \"quoted\"";
    r.knobs = {{"env_scheme", "line\nbreak"}, {"shading", "plain"}};
    t.rows.push_back(r);
    std::string csv = write_csv(t);
    std::string line = csv.substr(csv.find('\n') + 1);
    EXPECT_EQ(line, "\"a,b \"\"quoted\"\"\",,\"line\nbreak\",,plain,,,0,0,0,0,0\n");
}

TEST(Report, UnknownKnobThrows) {
    Table t;
    Row r;
    r.config = "x";
    r.knobs = {{"sppp", "4"}};
    t.rows.push_back(r);
    EXPECT_THROW(write_csv(t), std::invalid_argument);
    EXPECT_THROW(write_markdown(t), std::invalid_argument);
}

TEST(Report, MarkFrontLeavesTheReferenceOff) {
    Table t = sweep_table();
    mark_front(t);
    std::vector<bool> got;
    for (const Row& r : t.rows) got.push_back(r.on_front);
    // spp=1 (10 ms), math=fast (30 ms, 0.06), spp=4 (40 ms, 0.04), spp=16 (160 ms, 0.02); math=double is
    // slower than spp=4 at the same error.
    EXPECT_EQ(got, (std::vector<bool>{false, true, true, true, true, false}));
}

TEST(Report, Markdown) {
    Table t = sweep_table();
    mark_front(t);
    t.rows[4].config = "fast|er";
    std::string md = write_markdown(t, {"spp: reading one", "math: reading two"});
    std::string head =
        "| front | config | env_samples | env_scheme | spp | shading | tessellation | math | time_ms "
        "| rmse | max_abs | psnr | ssim |\n|:-:|---|---|---|---|---|---|---|--:|--:|--:|--:|--:|\n";
    ASSERT_EQ(md.substr(0, head.size()), head);
    EXPECT_NE(md.find("\n|  | reference (reference) |  |  | 64 |  |  | double | 900 | 0 | 0 | inf | 1 |\n"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("\n| ✓ | spp=1 |  |  | 1 |  |  | exact | 10 | 0.08 | 0.32 | 21.9382 | 0.92 |\n"),
              std::string::npos)
        << md;
    EXPECT_NE(md.find("| ✓ | fast\\|er |"), std::string::npos) << md;
    EXPECT_NE(md.find("|\n\n- spp: reading one\n- math: reading two\n"), std::string::npos) << md;
    EXPECT_EQ(md.substr(md.size() - 1), "\n");
    // Every table line has the same number of unescaped cell separators.
    size_t pos = 0, lines = 0;
    while (pos < md.size() && md[pos] == '|') {
        size_t end = md.find('\n', pos);
        std::string l = md.substr(pos, end - pos);
        size_t bars = 0;
        for (size_t i = 0; i < l.size(); ++i) bars += l[i] == '|' && (i == 0 || l[i - 1] != '\\');
        EXPECT_EQ(bars, 14u) << l;
        pos = end + 1;
        ++lines;
    }
    EXPECT_EQ(lines, 8u);
}

TEST(Report, MarkdownWithoutReadings) {
    std::string md = write_markdown(sweep_table());
    EXPECT_EQ(md.find("\n\n"), std::string::npos);
}

} // namespace
} // namespace lobe::tradeoff
