// bench's CSV files (csv_table.h): RFC 4180 quoting, numbers that read back, and the reader.
#include "csv_table.h"

#include <gtest/gtest.h>

#include <cmath>

namespace shadecheck {
namespace {

TEST(CsvTable, QuotesFieldsWithCommasQuotesOrLineBreaksOnly) {
    EXPECT_EQ(csvField("plain"), "plain");
    EXPECT_EQ(csvField("a,b"), "\"a,b\"");
    EXPECT_EQ(csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
    EXPECT_EQ(csvField("two\nlines"), "\"two\nlines\"");
    EXPECT_EQ(csvField(""), "");
}

TEST(CsvTable, WritesAHeaderAndRowsEndedByCrLf) {
    CsvTable t{{"backend", "time_ms"}, {{"gl-llvmpipe", "1.5"}, {"a,b", "2"}}};
    EXPECT_EQ(csvText(t), "backend,time_ms\r\ngl-llvmpipe,1.5\r\n\"a,b\",2\r\n");
}

TEST(CsvTable, NumbersAreTheShortestTextThatReadsBack) {
    EXPECT_EQ(csvNumber(0.1), "0.1");
    EXPECT_EQ(csvNumber(2.0), "2");
    EXPECT_EQ(csvNumber(1.0 / 3.0), "0.3333333333333333");
    EXPECT_EQ(csvNumber(std::nan("")), "nan");
    EXPECT_EQ(csvNumber(-INFINITY), "-inf");
}

TEST(CsvTable, ReadsBackWhatItWrites) {
    CsvTable t{{"a", "b", "c"}, {{"x,y", "say \"hi\"", "two\r\nlines"}, {"", "1", "2"}}};
    Result<CsvTable> back = parseCsv(csvText(t));
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(back->header, t.header);
    EXPECT_EQ(back->rows, t.rows);
    EXPECT_EQ(back->column("c"), 2);
    EXPECT_EQ(back->column("d"), -1);
}

TEST(CsvTable, RejectsAnUnterminatedQuoteAndARowOfAnotherWidth) {
    EXPECT_FALSE(parseCsv("a,b\r\n\"x,1\r\n"));
    Result<CsvTable> ragged = parseCsv("a,b\r\n1,2\r\n3\r\n");
    ASSERT_FALSE(ragged);
    EXPECT_EQ(ragged.error().message, "row 2 has 1 fields, the header 2");
}

}  // namespace
}  // namespace shadecheck
